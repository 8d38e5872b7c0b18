// Sun declination and Earth-Sun distance factor of a season (see season.h for the formulas and sources).
#include "thermal/season.h"

#include "core/number_format.h"

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"
#include "thermal/thermal_constants.h"

namespace rtb::thermal {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void check_day(const Season& season) {
  if (season.kind == SeasonKind::DayOfYear &&
      !(std::isfinite(season.day_of_year) && season.day_of_year >= 1.0 && season.day_of_year < 366.0)) {
    throw ConfigError("thermal season: day_of_year = " + format_number(season.day_of_year, 6) +
                      " is outside [1, 366); give the day number of the year (1 = 1 January)");
  }
}

}  // namespace

double sun_declination(const Season& season) {
  check_day(season);
  switch (season.kind) {
    case SeasonKind::VernalEquinox:
    case SeasonKind::AutumnEquinox:
      return 0.0;
    case SeasonKind::SummerSolstice:
      return kObliquityDeg * kDeg;
    case SeasonKind::WinterSolstice:
      return -kObliquityDeg * kDeg;
    case SeasonKind::DayOfYear:
      return 23.45 * kDeg * std::sin(2.0 * std::numbers::pi * (284.0 + season.day_of_year) / 365.0);
  }
  return 0.0;
}

double season_day_number(const Season& season) {
  check_day(season);
  switch (season.kind) {
    case SeasonKind::VernalEquinox: return 80.0;
    case SeasonKind::SummerSolstice: return 172.0;
    case SeasonKind::AutumnEquinox: return 266.0;
    case SeasonKind::WinterSolstice: return 355.0;
    case SeasonKind::DayOfYear: return season.day_of_year;
  }
  return 80.0;
}

double sun_distance_factor(const Season& season) {
  return 1.0 + 0.033 * std::cos(2.0 * std::numbers::pi * season_day_number(season) / 365.0);
}

Season parse_season(const std::string& text) {
  if (text == "equinox" || text == "vernal" || text == "vernal_equinox") return {SeasonKind::VernalEquinox, 80.0};
  if (text == "summer" || text == "summer_solstice") return {SeasonKind::SummerSolstice, 172.0};
  if (text == "autumn" || text == "autumn_equinox") return {SeasonKind::AutumnEquinox, 266.0};
  if (text == "winter" || text == "winter_solstice") return {SeasonKind::WinterSolstice, 355.0};
  if (text.rfind("day:", 0) == 0) {
    std::size_t used = 0;
    double day = 0.0;
    try {
      day = std::stod(text.substr(4), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != text.size() - 4) {
      throw ConfigError("thermal season '" + text + "': after 'day:' give the day of the year, e.g. day:80");
    }
    const Season s{SeasonKind::DayOfYear, day};
    check_day(s);
    return s;
  }
  throw ConfigError("thermal season '" + text +
                    "' is not known; use equinox, summer, autumn, winter or day:N (N = day of year)");
}

const char* season_name(SeasonKind kind) {
  switch (kind) {
    case SeasonKind::VernalEquinox: return "vernal_equinox";
    case SeasonKind::SummerSolstice: return "summer_solstice";
    case SeasonKind::AutumnEquinox: return "autumn_equinox";
    case SeasonKind::WinterSolstice: return "winter_solstice";
    case SeasonKind::DayOfYear: return "day_of_year";
  }
  return "unknown";
}

}  // namespace rtb::thermal
