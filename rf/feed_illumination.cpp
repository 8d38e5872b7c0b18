// cos^q feed: power gain and the exponent for an edge illumination (rf/feed_illumination.h).
#include "rf/feed_illumination.h"

#include <cmath>
#include <fmt/format.h>

#include "core/error.h"

namespace rtb::rf {

double feed_power_gain(const CosQFeed& feed, double theta) {
  const double c = std::cos(theta);
  if (!(c > 0)) return 0.0;
  return 2.0 * (2.0 * feed.q + 1.0) * std::pow(c, 2.0 * feed.q);
}

double feed_exponent_for_edge_taper(double edge_taper_db, double feed_log_cos, double spreading_db) {
  if (!std::isfinite(edge_taper_db) || edge_taper_db > 0)
    throw ConfigError(fmt::format("edge_taper_db {:.6g}: the edge illumination must be a finite number <= 0 dB "
                                  "(e.g. -12)", edge_taper_db));
  if (!(feed_log_cos < 0)) {
    // The rim is on the feed axis (no aperture): no feed taper possible; only the spreading loss remains.
    throw ConfigError("edge_taper_db: the aperture rim is seen on the feed axis; give an aperture diameter > 0");
  }
  const double q = (edge_taper_db - spreading_db) / feed_log_cos;
  if (q < 0)
    throw ConfigError(fmt::format(
        "edge_taper_db {:.6g}: the spherical spreading loss alone tapers the rim by {:.6g} dB; ask for an edge "
        "illumination of at most that (a more negative number)", edge_taper_db, spreading_db));
  return q;
}

}  // namespace rtb::rf
