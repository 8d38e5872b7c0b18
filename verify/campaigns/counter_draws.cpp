// Philox draws (see counter_draws.h).
#include "verify/campaigns/counter_draws.h"

#include <cmath>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#include <Random123/philox.h>
#pragma GCC diagnostic pop

namespace rtb::verify {

namespace {
double to_open_unit(std::uint64_t bits) {
  // (k + 1/2) 2^-53 for the top 53 bits k: in (0, 1), symmetric about 1/2.
  return (double(bits >> 11) + 0.5) * 0x1.0p-53;
}
}  // namespace

UniformPair philox_uniform_pair(std::uint64_t seed, std::uint64_t draw, std::uint32_t stream) {
  r123::Philox4x32 rng;
  r123::Philox4x32::key_type key = {{std::uint32_t(seed), std::uint32_t(seed >> 32)}};
  r123::Philox4x32::ctr_type ctr = {{std::uint32_t(draw), std::uint32_t(draw >> 32), stream, 0u}};
  const auto out = rng(ctr, key);
  const std::uint64_t a = (std::uint64_t(out.v[0]) << 32) | out.v[1];
  const std::uint64_t b = (std::uint64_t(out.v[2]) << 32) | out.v[3];
  return {to_open_unit(a), to_open_unit(b)};
}

std::uint32_t philox_stream_of(const std::string& name) {
  std::uint32_t h = 2166136261u;
  for (unsigned char ch : name) h = (h ^ ch) * 16777619u;
  return h;
}

double philox_normal(std::uint64_t seed, std::uint64_t draw, std::uint32_t stream) {
  const auto u = philox_uniform_pair(seed, draw, stream);
  return std::sqrt(-2.0 * std::log(u.u1)) * std::cos(2.0 * M_PI * u.u2);
}

double philox_symmetric_uniform(std::uint64_t seed, std::uint64_t draw, std::uint32_t stream) {
  return 2.0 * philox_uniform_pair(seed, draw, stream).u1 - 1.0;
}

}  // namespace rtb::verify
