#include "bala/standin/person_stream.h"

#include <stdexcept>

namespace bala {
namespace standin {

PersonStream::PersonStream(World& world, person::SceneLibrary library, const person::VariationRanges& ranges,
                           const person::ScheduleSpec& schedule)
    : library_(std::move(library)), person_world_(world), world_variation_(schedule.world_variation) {
  // StreamScheduler reports an unknown scene as std::out_of_range from the library; make
  // every schedule problem one kind of error for the caller.
  try {
    scheduler_ = std::make_unique<person::StreamScheduler>(library_, ranges, schedule, person_world_, person_world_);
  } catch (const std::out_of_range& e) {
    throw std::invalid_argument(e.what());
  }
  attachment_ = std::make_unique<PersonEngineAttachment>(world, *scheduler_);
}

std::vector<SkeletonFrame> PersonStream::skeleton() const {
  std::vector<SkeletonFrame> frames;
  const person::PosedBody& body = scheduler_->pose();
  if (!body.visible) return frames;
  frames.reserve(person::kSkeletonJointCount);
  for (int j = 0; j < person::kSkeletonJointCount; ++j)
    frames.emplace_back(person::skeletonJointName(static_cast<person::SkeletonJoint>(j)), body.skeleton[j]);
  return frames;
}

bool PersonStream::setScene(const std::string& scene, std::uint32_t seed, std::string* error) {
  return scheduler_->setScene(scene, seed, error);
}

bool PersonStream::demonstrate(const std::string& scene, std::uint32_t seed, double* start, double* end,
                               std::string* error) {
  return scheduler_->demonstrate(scene, seed, start, end, error);
}

}  // namespace standin
}  // namespace bala
