// Episodic memory of q_learner: per learned scene, the LSTM verb vectors of the frames the
// human confirmed as that scene (an answer's evidence, its follow-through, a label, a
// demonstration), as unit vectors, at most `capacity` per scene.
//
// Why, next to the Q matrix: the Q matrix reads words, and a new scene that shares its words with
// a learned one (take_phone next to do_nothing, both "person", "stand", "take") looks known
// there. The verb vectors the words were read from still differ: the distance of a frame's
// vector to the nearest remembered one ranks frames of an unlearned scene above those of learned
// ones better than the word-based novelty does (doc/learner.md, "Episodic memory" and "Novelty
// score"; doc/experiments.md). This is the open-set anchor of nearest-neighbour distance
// (a frame far from every example of every known class is none of them).
//
// A full scene keeps its memory diverse: a new vector replaces the stored one it is nearest to
// (the most redundant one), so the memory covers the scene's variety instead of its latest
// seconds.
#pragma once

#include <cstddef>
#include <vector>

namespace bala {

class EpisodicMemory {
 public:
  using Vector = std::vector<float>;
  static constexpr std::size_t kNotStored = static_cast<std::size_t>(-1);

  // Scales v to unit length; false (v unchanged) when it is empty, not finite or zero.
  static bool normalise(Vector* v);
  // a . b, summed in double (a and b of one length): the cosine of two unit vectors.
  static float dot(const Vector& a, const Vector& b);

  std::size_t columns() const { return scenes_.size(); }
  void addColumn() { scenes_.emplace_back(); }
  void removeColumn(std::size_t column);
  void clear() { scenes_.clear(); }
  // Length of the stored vectors (0 while none is stored).
  std::size_t dim() const;
  std::size_t size() const;  // exemplars over all scenes

  const std::vector<Vector>& exemplars(std::size_t column) const { return scenes_.at(column); }
  std::vector<Vector>& exemplars(std::size_t column) { return scenes_.at(column); }

  // The highest cosine of unit vector v to a stored exemplar (of any scene), or -2 when there is
  // none of v's length.
  // column (when not null) gets the scene of that exemplar (unchanged when there is none).
  float nearest(const Vector& unit, std::size_t* column = nullptr) const;

  // Adds unit vector v to list (one scene's exemplars): appended while under capacity, else it
  // replaces the exemplar it is nearest to. Returns the slot written (kNotStored: capacity 0).
  static std::size_t add(std::vector<Vector>* list, const Vector& unit, std::size_t capacity);

 private:
  std::vector<std::vector<Vector>> scenes_;  // column order, as the Q matrix
};

}  // namespace bala
