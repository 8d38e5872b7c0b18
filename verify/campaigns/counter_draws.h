// Counter-based random draws for Monte Carlo campaigns: the Philox-4x32-10 generator of Salmon, Moraes, Dror
// and Shaw ("Parallel random numbers: as easy as 1, 2, 3", SC'11, 2011; Random123 library, Debian
// librandom123-dev), keyed by the campaign's seed, with the counter (draw, stream): a draw's numbers are a
// pure function of (seed, draw, stream), never of which worker computes them or in which order. A campaign's
// stream of a scattered value is the 32-bit FNV-1a hash of its key path (Fowler, Noll and Vo; IETF
// draft-eastlake-fnv), so that a value's draws do not depend on which other values the campaign scatters.
// Normal variates by the Box-Muller transform (Box and Muller, "A note on the generation of random normal
// deviates", Ann. Math. Stat. 29, 1958) of the two 64-bit halves of one Philox output block.
#pragma once
#include <cstdint>
#include <string>

namespace rtb::verify {

// Two independent uniforms in (0, 1) (never 0 or 1: 53-bit mantissas offset by half an ulp).
struct UniformPair {
  double u1 = 0.5, u2 = 0.5;
};

UniformPair philox_uniform_pair(std::uint64_t seed, std::uint64_t draw, std::uint32_t stream);

// The stream of a named value: FNV-1a of its bytes (offset basis 2166136261, prime 16777619).
std::uint32_t philox_stream_of(const std::string& name);

// A standard normal variate N(0, 1) of (seed, draw, stream).
double philox_normal(std::uint64_t seed, std::uint64_t draw, std::uint32_t stream);

// A uniform variate on (-1, 1) of (seed, draw, stream).
double philox_symmetric_uniform(std::uint64_t seed, std::uint64_t draw, std::uint32_t stream);

}  // namespace rtb::verify
