#include "usvplan/report/plan_json.hpp"

#include <cmath>

#include "usvplan/data/geo.hpp"

namespace usvplan {

nlohmann::json numberOrNull(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json pointToJson(Vec2 p) { return nlohmann::json::array({numberOrNull(p.x), numberOrNull(p.y)}); }

nlohmann::json geoPathToJson(const LocalProjection& projection, const std::vector<Vec2>& path) {
  nlohmann::json out = nlohmann::json::array();
  for (const LatLon& g : projection.toLatLon(path)) out.push_back(nlohmann::json::array({numberOrNull(g.lat), numberOrNull(g.lon)}));
  return out;
}

nlohmann::json planResultToJson(const PlanResult& r, const PlanJsonOptions& options) {
  nlohmann::json path = nlohmann::json::array();
  for (const Vec2& p : r.path) path.push_back(pointToJson(p));
  nlohmann::json j;
  j["planner"] = r.planner;
  j["feasible"] = r.feasible;
  j["path"] = std::move(path);
  if (options.origin) j["path_geo"] = geoPathToJson(LocalProjection(*options.origin), r.path);
  j["path_length"] = numberOrNull(r.path_length);
  j["sailing_time"] = numberOrNull(r.sailing_time);
  if (options.timings) j["compute_time"] = numberOrNull(r.compute_time);
  j["iterations"] = r.iterations;
  j["tree_size"] = r.tree_size;
  j["message"] = r.message;
  nlohmann::json extra = nlohmann::json::object();
  for (const auto& [name, value] : r.extra) {
    // A planner's own CPU figures (the reference's compute_time_h, ...) are timings too.
    if (!options.timings && name.rfind("compute_time", 0) == 0) continue;
    extra[name] = numberOrNull(value);
  }
  j["extra"] = std::move(extra);
  if (!r.tree.empty()) {
    nlohmann::json tree = nlohmann::json::array();
    for (const auto& [a, b] : r.tree) tree.push_back(nlohmann::json::array({pointToJson(a), pointToJson(b)}));
    j["tree"] = std::move(tree);
  }
  return j;
}

}  // namespace usvplan
