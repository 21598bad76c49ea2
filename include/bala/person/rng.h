// Deterministic random numbers for the stand-in: the same seed gives the same values, bit for
// bit, on every platform (the standard library's distributions are implementation-defined,
// so bala draws its own from xoshiro256**).
#pragma once

#include <cstdint>
#include <string>

namespace bala {
namespace person {

// FNV-1a hash of a text, to name independent random streams ("camera", "object:cup").
std::uint64_t hashName(const std::string& name);

class Rng {
 public:
  // A stream identified by (seed, name, index): streams with different names or indices are
  // independent, so adding a draw to one consumer never changes what another one gets.
  explicit Rng(std::uint64_t seed, const std::string& name = "", std::uint64_t index = 0);

  std::uint64_t next();                  // 64 random bits
  double uniform();                      // [0, 1)
  double uniform(double lo, double hi);  // [lo, hi); lo when lo == hi
  double normal();                       // standard normal (Box-Muller)
  bool bernoulli(double probability);    // true with the given probability
  // Integer in [0, n) (n > 0), unbiased.
  std::uint64_t below(std::uint64_t n);

 private:
  std::uint64_t s_[4];
};

}  // namespace person
}  // namespace bala
