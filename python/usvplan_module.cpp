// The Python module: usvplan from Python, with NumPy arrays. The same library calls as the CLI,
// so the same seed gives the same figures; the GIL is released while planning and simulating.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <filesystem>
#include <optional>
#include <string>

#include "usvplan/core/error.hpp"
#include "usvplan/cost/sailing_time.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/mission/fleet.hpp"
#include "usvplan/report/fleet_json.hpp"
#include "usvplan/report/mission_json.hpp"
#include "usvplan/report/plan_json.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/report/sim_json.hpp"
#include "usvplan/sim/parameter_catalog.hpp"
#include "usvplan/sim/fleet.hpp"
#include "usvplan/sim/simulator.hpp"
#include "usvplan/version.hpp"

namespace py = pybind11;
using namespace usvplan;

namespace {

/// nlohmann::json -> Python objects via the json module (simple and exact: the text is ours).
py::object jsonToPython(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

Vec2 toVec2(const py::object& o, const char* what) {
  auto seq = o.cast<std::vector<double>>();
  if (seq.size() != 2) throw py::value_error(std::string(what) + ": expected (x, y)");
  return {seq[0], seq[1]};
}

py::array_t<double> pointsToArray(const std::vector<Vec2>& pts) {
  py::array_t<double> a({static_cast<py::ssize_t>(pts.size()), static_cast<py::ssize_t>(2)});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    m(static_cast<py::ssize_t>(i), 0) = pts[i].x;
    m(static_cast<py::ssize_t>(i), 1) = pts[i].y;
  }
  return a;
}

py::array legsArray(const nlohmann::json& legs);

struct PyPlanResult {
  PlanResult result;
  std::uint64_t seed{0};
  std::optional<MissionPlan> mission;  ///< with a mission: the order and every leg
  std::optional<FleetPlan> fleet;      ///< with a fleet: the allocation and every vessel's voyage
  std::shared_ptr<const Scenario> scenario;
};

/// A structured array from rows of JSON records: `text` fields as <U32, the others float64
/// (null: +inf for times, NaN otherwise is not needed: every number here is a time or a length).
py::array recordArray(const nlohmann::json& rows, const std::vector<const char*>& text, const std::vector<const char*>& numbers,
                      const std::vector<const char*>& counts = {}) {
  py::list names, formats;
  for (const char* n : text) names.append(n), formats.append("<U32");
  for (const char* n : numbers) names.append(n), formats.append("<f8");
  for (const char* n : counts) names.append(n), formats.append("<i8");
  py::dict spec;
  spec["names"] = names;
  spec["formats"] = formats;
  py::list out;
  for (const auto& r : rows) {
    py::list row;
    for (const char* n : text) row.append(r[n].get<std::string>());
    for (const char* n : numbers) row.append(r[n].is_number() ? r[n].get<double>() : std::numeric_limits<double>::infinity());
    for (const char* n : counts) row.append(r[n].get<long>());
    out.append(py::tuple(row));
  }
  return py::module_::import("numpy").attr("array")(out, py::dtype::from_args(spec));
}

/// Each vessel's JSON record with its positions as (N, 2) arrays (path, and from a run the
/// planned path and the trajectory as a structured array).
py::list fleetVesselDicts(const nlohmann::json& fleet) {
  py::list out;
  for (const auto& v : fleet) {
    py::dict d = jsonToPython(v).cast<py::dict>();
    std::vector<Vec2> path;
    for (const auto& p : v["path"]) path.push_back({p[0].is_number() ? p[0].get<double>() : NAN, p[1].is_number() ? p[1].get<double>() : NAN});
    d["path"] = pointsToArray(path);
    if (v.contains("trajectory")) {
      py::list names, formats;
      for (const char* n : {"t", "x", "y", "heading", "u", "r"}) names.append(n), formats.append("<f8");
      py::dict spec;
      spec["names"] = names;
      spec["formats"] = formats;
      py::list rows;
      for (const auto& p : v["trajectory"]) rows.append(py::make_tuple(p[0].get<double>(), p[1].get<double>(), p[2].get<double>(),
                                                                        p[3].get<double>(), p[4].get<double>(), p[5].get<double>()));
      d["trajectory"] = py::module_::import("numpy").attr("array")(rows, py::dtype::from_args(spec));
    }
    if (v.contains("mission") && v["mission"].is_object()) d["legs"] = legsArray(v["mission"]["legs"]);
    out.append(d);
  }
  return out;
}

/// A mission's legs as a structured array: from, to (names), sailing_time, path_length,
/// departure_time, arrival_time.
py::array legsArray(const nlohmann::json& legs) {
  py::list names, formats;
  for (const char* n : {"from", "to"}) names.append(n), formats.append("<U32");
  for (const char* n : {"sailing_time", "path_length", "departure_time", "arrival_time"}) names.append(n), formats.append("<f8");
  py::dict spec;
  spec["names"] = names;
  spec["formats"] = formats;
  py::list rows;
  auto number = [](const nlohmann::json& v) { return v.is_number() ? v.get<double>() : std::numeric_limits<double>::infinity(); };
  for (const auto& l : legs)
    rows.append(py::make_tuple(l["from"].get<std::string>(), l["to"].get<std::string>(), number(l["sailing_time"]),
                               number(l["path_length"]), number(l["departure_time"]), number(l["arrival_time"])));
  return py::module_::import("numpy").attr("array")(rows, py::dtype::from_args(spec));
}

struct PySimResult {
  SimResult result;
  std::shared_ptr<const Scenario> scenario;
  std::optional<FleetSimResult> fleet;  ///< with a fleet: every vessel's run
};

/// The fleet's figures as one SimResult (the single-run properties): every vessel at its end,
/// the distinct collisions, distances and times summed.
SimResult fleetAsOne(const FleetSimResult& f) {
  SimResult r;
  r.global_planner = f.global_planner;
  r.local_planner = f.local_planner;
  r.seed = f.seed;
  r.reached_goal = f.reached_goal;
  r.collisions = f.collisions;
  r.compute_time = f.compute_time;
  r.message = f.message;
  for (const FleetVesselRun& v : f.vessels) {
    r.path_length += v.result.path_length;
    r.sailing_time += v.result.sailing_time;
  }
  return r;
}

Scenario withOverrides(const Scenario& s, const py::object& start, const py::object& goal) {
  std::optional<Vec2> st, gl;
  if (!start.is_none()) st = toVec2(start, "start");
  if (!goal.is_none()) gl = toVec2(goal, "goal");
  if (!st && !gl) return s;
  return s.withStartGoal(st, gl);
}

/// A local planner written in Python: a callable that receives what the vessel senses (a dict,
/// see observation()) and returns (u, r), the surge speed and yaw rate to command. It runs
/// through the same simulator stages, metrics and COLREGs judge as the built-in planners.
class PythonLocalPlanner final : public LocalPlanner {
 public:
  PythonLocalPlanner(py::object fn, std::string name) : fn_(std::move(fn)), name_(std::move(name)) {}
  ~PythonLocalPlanner() override {
    py::gil_scoped_acquire gil;
    fn_ = py::object();
  }
  std::string name() const override { return name_; }

  LocalDecision decide(const LocalContext& ctx) override {
    py::gil_scoped_acquire gil;
    const py::object out = fn_(observation(ctx));
    LocalDecision d;
    if (py::isinstance<py::dict>(out)) {
      const py::dict dict = out.cast<py::dict>();
      d.command.u = dict["u"].cast<double>();
      d.command.r = dict["r"].cast<double>();
      if (dict.contains("note")) d.note = dict["note"].cast<std::string>();
    } else {
      const auto ur = out.cast<std::pair<double, double>>();
      d.command = {ur.first, ur.second};
    }
    if (!std::isfinite(d.command.u) || !std::isfinite(d.command.r))
      throw InputError("", "local", name_ + " returned a command that is not finite (u, r must be numbers)");
    return d;
  }

  /// What the vessel senses this control step, in SI units (m, s, m/s, rad, rad/s).
  static py::dict observation(const LocalContext& ctx) {
    py::dict own;
    own["x"] = ctx.own.position.x;
    own["y"] = ctx.own.position.y;
    own["heading"] = ctx.own.heading;
    own["u"] = ctx.own.u;
    own["v"] = ctx.own.v;
    own["r"] = ctx.own.r;
    py::list ships;
    for (const ObservedShip& s : ctx.ships) {
      py::dict d;
      d["name"] = s.name;
      d["radius"] = s.radius;
      d["x"] = s.position.x;
      d["y"] = s.position.y;
      d["vx"] = s.velocity.x;
      d["vy"] = s.velocity.y;
      ships.append(d);
    }
    const VesselSpec& v = ctx.scenario->vessel;
    py::dict vessel;
    vessel["speed"] = v.speed;
    vessel["max_yaw_rate"] = v.max_yaw_rate;
    vessel["max_accel"] = v.max_accel;
    vessel["max_yaw_accel"] = v.max_yaw_accel;
    vessel["radius"] = v.radius;
    const Vec2 c = ctx.scenario->current->at(ctx.own.position, ctx.t);
    py::dict obs;
    obs["t"] = ctx.t;
    obs["dt"] = ctx.dt;
    obs["own"] = own;
    obs["ships"] = ships;
    obs["current"] = py::make_tuple(c.x, c.y);
    obs["lookahead"] = py::make_tuple(ctx.lookahead.x, ctx.lookahead.y);
    obs["goal"] = py::make_tuple(ctx.goal.x, ctx.goal.y);
    obs["goal_tolerance"] = ctx.scenario->goal.tolerance;
    obs["path"] = ctx.global_path ? pointsToArray(*ctx.global_path) : pointsToArray({});
    obs["path_index"] = ctx.path_index;
    obs["vessel"] = vessel;
    return obs;
  }

 private:
  py::object fn_;
  std::string name_;
};

/// `local`: a registered name, one the scenario defines, or a Python callable.
std::unique_ptr<LocalPlanner> localPlannerFor(const py::object& local, const Scenario& s) {
  if (py::isinstance<py::str>(local)) return makeLocalPlanner(local.cast<std::string>(), s);
  if (!PyCallable_Check(local.ptr())) throw py::type_error("local: a planner name or a callable (observation) -> (u, r)");
  const std::string name = py::hasattr(local, "__name__") ? local.attr("__name__").cast<std::string>() : "python";
  return std::make_unique<PythonLocalPlanner>(local, name);
}

/// A simulation a Python loop steps through (usvplan.Simulation).
struct PySimulation {
  std::shared_ptr<const Scenario> scenario;
  std::unique_ptr<GlobalPlanner> global;
  std::unique_ptr<LocalPlanner> local;
  std::unique_ptr<Simulation> sim;  // last: destroyed first
};

py::dict stateDict(const VesselState& s) {
  py::dict d;
  d["x"] = s.position.x;
  d["y"] = s.position.y;
  d["heading"] = s.heading;
  d["u"] = s.u;
  d["v"] = s.v;
  d["r"] = s.r;
  return d;
}

}  // namespace

PYBIND11_MODULE(usvplan, m) {
  m.doc() = R"doc(usvplan: current-aware, COLREGs-aware path planning and simulation for unmanned surface vessels.

Load a scenario, plan a global route, simulate a voyage:

    import usvplan
    s = usvplan.load_scenario("scenarios/scene1-currents.yaml")
    r = usvplan.plan(s, planner="coc-rrtstar", seed=1)
    print(r.sailing_time, r.path.shape)
    sim = usvplan.simulate(s, global_planner="coc-rrtstar", local="proposed", seed=1)
    print(sim.reached_goal, sim.collisions, sim.trajectory["x"][:5])

Units are SI (m, s, m/s, rad); x east, y north; angles counter-clockwise from east.
Bad scenarios raise ValueError whose message names the key path (e.g. "ships[2].velocity").)doc";
  // The library's version, from project() in CMakeLists.txt (usvplan/version.hpp).
  m.attr("__version__") = USVPLAN_VERSION;

  // InputError (bad input) -> ValueError; other usvplan errors -> RuntimeError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const InfeasibleError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });

  py::class_<Scenario, std::shared_ptr<Scenario>>(m, "Scenario", "A validated scenario (format 1, docs/scenario-format.md).")
      .def_static(
          "from_dict",
          [](const py::dict& d, const std::string& base_dir) {
            // JSON is a subset of YAML, so the dict goes through the very same loader and validation.
            const std::string text = py::module_::import("json").attr("dumps")(d).cast<std::string>();
            return std::make_shared<Scenario>(loadScenarioFromString(text, base_dir, "<dict>"));
          },
          py::arg("d"), py::arg("base_dir") = ".",
          "Builds a scenario from a dict with the keys of a scenario file; relative file names resolve against base_dir.\n"
          "Raises ValueError naming the key path when the dict is not a valid scenario.")
      .def_property_readonly("name", [](const Scenario& s) { return s.name; })
      .def_property_readonly("description", [](const Scenario& s) { return s.description; })
      .def_property_readonly("bounds", [](const Scenario& s) {
        return py::make_tuple(py::make_tuple(s.bounds.min.x, s.bounds.min.y), py::make_tuple(s.bounds.max.x, s.bounds.max.y));
      }, "((xmin, ymin), (xmax, ymax)) in m")
      .def_property_readonly("start", [](const Scenario& s) { return py::make_tuple(s.start.position.x, s.start.position.y); })
      .def_property_readonly("start_heading", [](const Scenario& s) { return s.start.heading; }, "rad, counter-clockwise from east")
      .def_property_readonly("goal", [](const Scenario& s) { return py::make_tuple(s.goal.position.x, s.goal.position.y); })
      .def_property_readonly("goal_tolerance", [](const Scenario& s) { return s.goal.tolerance; })
      .def_property_readonly("vessel_speed", [](const Scenario& s) { return s.vessel.speed; }, "still-water speed, m/s")
      .def_property_readonly("fleet", [](const Scenario& s) {
        py::list out;
        for (const FleetVessel& f : s.fleet) {
          py::dict d;
          d["name"] = f.name;
          d["start"] = py::make_tuple(f.start.position.x, f.start.position.y);
          d["heading"] = f.start.heading;
          d["speed"] = f.vessel.speed;
          d["radius"] = f.vessel.radius;
          d["goal"] = f.goal ? py::object(py::make_tuple(f.goal->position.x, f.goal->position.y)) : py::object(py::none());
          out.append(d);
        }
        return out;
      }, "the fleet (docs/fleet.md): a list of dicts name, start, heading, speed, radius, goal (None: ends at its last target); empty without one")
      .def_property_readonly("islands", [](const Scenario& s) {
        py::list out;
        for (const auto& p : s.islands.polygons()) out.append(pointsToArray(p));
        return out;
      }, "real island outlines, a list of (N, 2) arrays")
      .def_property_readonly("inflated_islands", [](const Scenario& s) {
        py::list out;
        for (const auto& p : s.inflated_islands.polygons()) out.append(pointsToArray(p));
        return out;
      }, "eq. 2 outlines the planners avoid, a list of (N, 2) arrays")
      .def_property_readonly("ships", [](const Scenario& s) {
        py::list out;
        for (const auto& sh : s.ships) out.append(sh.name);
        return out;
      }, "names of the threat ships")
      .def(
          "current",
          [](const Scenario& s, py::array_t<double, py::array::forcecast> x, py::array_t<double, py::array::forcecast> y, double t) {
            if (x.ndim() != y.ndim() || x.size() != y.size()) throw py::value_error("current: x and y must have the same shape");
            std::vector<py::ssize_t> shape(x.shape(), x.shape() + x.ndim());
            shape.push_back(2);
            py::array_t<double> out(shape);
            const double* px = x.data();
            const double* py_ = y.data();
            double* po = out.mutable_data();
            for (py::ssize_t i = 0; i < x.size(); ++i) {
              const Vec2 c = s.current->at({px[i], py_[i]}, t);
              po[2 * i] = c.x;
              po[2 * i + 1] = c.y;
            }
            return out;
          },
          py::arg("x"), py::arg("y"), py::arg("t") = 0.0,
          "Water velocity (m/s) at positions x, y (arrays of one shape, m) and time t (s): an array of shape x.shape + (2,).")
      .def("with_params", [](const Scenario& s, const py::dict& values) {
        auto out = std::make_shared<Scenario>(s);
        for (const auto& [k, v] : values) setParameter(out->params, k.cast<std::string>(), v.cast<double>());
        return out;
      }, py::arg("values"), "A copy with planner parameters set by name (checked as the scenario loader checks them).")
      .def_property_readonly("params", [](const Scenario& s) {
        py::dict d;
        for (const ParamInfo* p : allParameters()) d[py::str(p->name)] = effectiveValue(*p, s.params);
        return d;
      }, "every parameter's value in this scenario (the planner: block over the defaults)")
      .def("__repr__", [](const Scenario& s) {
        return "<usvplan.Scenario '" + s.name + "': " + std::to_string(s.islands.size()) + " islands, " +
               std::to_string(s.ships.size()) + " ships>";
      });

  m.def(
      "load_scenario", [](const std::string& path) { return std::make_shared<Scenario>(loadScenario(path)); },
      py::arg("path"), "Reads and validates a scenario file. Raises ValueError naming the file and key path when it is invalid.");

  py::class_<PyPlanResult>(m, "PlanResult", "The result of usvplan.plan().")
      .def_property_readonly("planner", [](const PyPlanResult& r) { return r.result.planner; })
      .def_property_readonly("seed", [](const PyPlanResult& r) { return r.seed; })
      .def_property_readonly("feasible", [](const PyPlanResult& r) { return r.result.feasible; })
      .def_property_readonly("path", [](const PyPlanResult& r) { return pointsToArray(r.result.path); }, "(N, 2) float64 array of [x, y], m")
      .def_property_readonly("path_length", [](const PyPlanResult& r) { return r.result.path_length; }, "eq. 4, m")
      .def_property_readonly("sailing_time", [](const PyPlanResult& r) { return r.result.sailing_time; }, "eq. 6, s (inf when infeasible)")
      .def_property_readonly("compute_time", [](const PyPlanResult& r) { return r.result.compute_time; }, "CPU s")
      .def_property_readonly("iterations", [](const PyPlanResult& r) { return r.result.iterations; })
      .def_property_readonly("tree_size", [](const PyPlanResult& r) { return r.result.tree_size; })
      .def_property_readonly("message", [](const PyPlanResult& r) { return r.result.message; })
      .def_property_readonly("mission", [](const PyPlanResult& r) -> py::object {
        if (!r.mission) return py::none();
        return jsonToPython(missionPlanToJson(*r.mission));
      }, "with a mission: {order, legs, total_time, order_lower_bound, ...} (the JSON's mission); else None")
      .def_property_readonly("fleet", [](const PyPlanResult& r) -> py::object {
        if (!r.fleet) return py::none();
        return fleetVesselDicts(fleetPlanToJson(*r.scenario, *r.fleet)["fleet"]);
      }, "with a fleet: per vessel a dict (the JSON's fleet[i]): name, order, sailing_time, total_time, path_length, "
         "path as an (N, 2) array, legs as a structured array; else None")
      .def_property_readonly("vessels", [](const PyPlanResult& r) -> py::object {
        if (!r.fleet) return py::none();
        nlohmann::json rows = fleetPlanToJson(*r.scenario, *r.fleet)["fleet"];
        for (auto& v : rows) v["targets"] = v["order"].size();
        return recordArray(rows, {"name"}, {"sailing_time", "total_time", "path_length"}, {"targets"});
      }, "with a fleet: a structured array, one record per vessel (name, sailing_time, total_time, path_length, targets)")
      .def_property_readonly("makespan", [](const PyPlanResult& r) -> py::object {
        if (!r.fleet) return py::none();
        return py::float_(r.fleet->makespan);
      }, "with a fleet: the latest vessel's total_time, s; else None")
      .def_property_readonly("total_time", [](const PyPlanResult& r) -> py::object {
        if (r.fleet) return py::float_(r.fleet->total_time);
        if (r.mission) return py::float_(r.mission->total_time);
        return py::none();
      }, "with a fleet: the vessels' total_time summed; with a mission: its total_time (dwells included); else None")
      .def_property_readonly("allocation", [](const PyPlanResult& r) -> py::object {
        if (!r.fleet) return py::none();
        return jsonToPython(fleetAllocationToJson(r.fleet->allocation));
      }, "with a fleet: the allocation (method, objective, makespan, total, lower_bound, gap, proven_optimal, ...)")
      .def_property_readonly("legs", [](const PyPlanResult& r) -> py::object {
        if (!r.mission) return py::none();
        return legsArray(missionPlanToJson(*r.mission)["legs"]);
      }, "with a mission: the legs as a structured array (from, to, sailing_time, path_length, departure_time, arrival_time)")
      .def("to_dict", [](const PyPlanResult& r) {
        nlohmann::json j = planResultToJson(r.result);
        j["seed"] = r.seed;
        if (r.mission) j["mission"] = missionPlanToJson(*r.mission);
        if (r.fleet) j = fleetPlanToJson(*r.scenario, *r.fleet);
        return jsonToPython(j);
      }, "The same record as `usvplan plan --json`.")
      .def("__repr__", [](const PyPlanResult& r) {
        return "<usvplan.PlanResult " + r.result.planner + (r.result.feasible ? " feasible" : " infeasible") +
               ", sailing_time=" + std::to_string(r.result.sailing_time) + " s>";
      });

  m.def(
      "plan",
      [](const Scenario& scenario, const std::string& planner, std::uint64_t seed, std::optional<std::uint64_t> iterations,
         std::optional<double> time_limit, const py::object& start, const py::object& goal) {
        const Scenario s = withOverrides(scenario, start, goal);
        auto p = makeGlobalPlanner(planner, s.params);
        PlanRequest request = voyagePlanRequest(s);
        request.budget.iterations = iterations;
        request.budget.time_limit = time_limit;
        PyPlanResult out;
        out.seed = seed;
        {
          py::gil_scoped_release release;
          Rng rng(seed);
          if (!s.fleet.empty()) {
            out.scenario = std::make_shared<const Scenario>(s);
            out.fleet = planFleet(*out.scenario, planner, request, seed);
            out.result.planner = p->name();
            out.result.feasible = out.fleet->feasible;
            out.result.compute_time = out.fleet->compute_time;
            out.result.message = out.fleet->message;
            for (const FleetVesselPlan& v : out.fleet->vessels) {
              out.result.path_length += v.voyage.path_length;
              out.result.sailing_time += v.voyage.feasible ? v.voyage.sailing_time : kInfinity;
              out.result.iterations += v.voyage.iterations;
            }
          } else if (s.mission) {
            out.mission = planMission(s, *p, request, rng);
            out.result = out.mission->voyage;
          } else {
            out.result = p->plan(request, rng);
          }
        }
        return out;
      },
      py::arg("scenario"), py::arg("planner") = "coc-rrtstar", py::arg("seed") = 1, py::arg("iterations") = py::none(),
      py::arg("time_limit") = py::none(), py::arg("start") = py::none(), py::arg("goal") = py::none(),
      R"doc(Plans a global route.

planner: astar, astar-bspline, astar-time, rrt, rrtstar, coc-rrtstar, reference, ompl-rrtstar, ...
seed: the same seed gives the same path, bit for bit (and the same as `usvplan plan --seed`).
iterations / time_limit: the budget (CPU s); None = the planner's documented default.
start / goal: (x, y) overriding the scenario's.
Returns a PlanResult (.path is an (N, 2) array). Raises ValueError for bad input.)doc");

  py::class_<PySimResult>(m, "SimResult", "The result of usvplan.simulate().")
      .def_property_readonly("reached_goal", [](const PySimResult& r) { return r.result.reached_goal; })
      .def_property_readonly("collisions", [](const PySimResult& r) { return r.result.collisions; })
      .def_property_readonly("path_length", [](const PySimResult& r) { return r.result.path_length; }, "distance sailed, m")
      .def_property_readonly("sailing_time", [](const PySimResult& r) { return r.result.sailing_time; }, "s")
      .def_property_readonly("compute_time", [](const PySimResult& r) { return r.result.compute_time; }, "CPU s, global + local")
      .def_property_readonly("seed", [](const PySimResult& r) { return r.result.seed; })
      .def_property_readonly("trajectory", [](const PySimResult& r) {
        // A structured array: columns by name (traj["x"]) and one record per control step.
        py::list names, formats;
        for (const char* n : {"t", "x", "y", "heading", "u", "r"}) {
          names.append(n);
          formats.append("<f8");
        }
        py::dict spec;
        spec["names"] = names;
        spec["formats"] = formats;
        const py::dtype dt = py::dtype::from_args(spec);
        py::array out(dt, std::vector<py::ssize_t>{static_cast<py::ssize_t>(r.result.trajectory.size())});
        static_assert(sizeof(TrajectorySample) == 6 * sizeof(double));
        if (!r.result.trajectory.empty())
          std::memcpy(out.mutable_data(), r.result.trajectory.data(), r.result.trajectory.size() * sizeof(TrajectorySample));
        return out;
      }, "structured array with fields t, x, y, heading, u, r (s, m, m, rad, m/s, rad/s)")
      .def_property_readonly("global_path", [](const PySimResult& r) {
        return pointsToArray(r.result.global_paths.empty() ? std::vector<Vec2>{} : r.result.global_paths.front());
      }, "the first global plan, (N, 2)")
      .def_property_readonly("mission", [](const PySimResult& r) -> py::object {
        if (!r.result.mission) return py::none();
        return jsonToPython(missionRunToJson(*r.result.mission));
      }, "with a mission: {order, legs, total_time, targets_reached, ...} as sailed; else None")
      .def_property_readonly("legs", [](const PySimResult& r) -> py::object {
        if (!r.result.mission) return py::none();
        return legsArray(missionRunToJson(*r.result.mission)["legs"]);
      }, "with a mission: the legs as sailed, a structured array (from, to, sailing_time, path_length, departure_time, arrival_time)")
      .def_property_readonly("encounters", [](const PySimResult& r) {
        if (r.fleet) {
          // Every vessel's encounters, each with the vessel it is of.
          nlohmann::json all = nlohmann::json::array();
          const nlohmann::json whole = fleetSimToJson(*r.fleet, r.scenario.get());
          for (const auto& v : whole["fleet"])
            for (auto e : v["encounters"]) {
              e["vessel"] = v["name"];
              all.push_back(e);
            }
          return jsonToPython(all);
        }
        return jsonToPython(simResultToJson(r.result, r.scenario.get())["encounters"]);
      }, "a list of dicts: ship, type, cpa, t_cpa, side, compliant, reason (with a fleet also vessel, for every vessel)")
      .def_property_readonly("fleet", [](const PySimResult& r) -> py::object {
        if (!r.fleet) return py::none();
        return fleetVesselDicts(fleetSimToJson(*r.fleet, r.scenario.get())["fleet"]);
      }, "with a fleet: per vessel a dict (the JSON's fleet[i]): name, order, collisions, encounters, total_time, path and "
         "trajectory as arrays, legs as a structured array; else None")
      .def_property_readonly("vessels", [](const PySimResult& r) -> py::object {
        if (!r.fleet) return py::none();
        nlohmann::json rows = fleetSimToJson(*r.fleet, r.scenario.get())["fleet"];
        for (auto& v : rows) {
          long compliant = 0, encounters = 0;
          for (const auto& e : v["encounters"])
            if (e["type"] != "none") ++encounters, compliant += e["compliant"].get<bool>() ? 1 : 0;
          v["encounters_judged"] = encounters;
          v["compliant"] = compliant;
          v["reached"] = v["reached_goal"].get<bool>() ? 1 : 0;
        }
        return recordArray(rows, {"name"}, {"sailing_time", "total_time", "path_length"},
                           {"targets_reached", "collisions", "fleet_collisions", "encounters_judged", "compliant", "reached"});
      }, "with a fleet: a structured array, one record per vessel (name, sailing_time, total_time, path_length, "
         "targets_reached, collisions, fleet_collisions, encounters_judged, compliant, reached)")
      .def_property_readonly("makespan", [](const PySimResult& r) -> py::object {
        if (!r.fleet) return py::none();
        return py::float_(r.fleet->makespan);
      }, "with a fleet: the latest vessel's total_time, s; else None")
      .def_property_readonly("total_time", [](const PySimResult& r) -> py::object {
        if (r.fleet) return py::float_(r.fleet->total_time);
        return py::none();
      }, "with a fleet: the vessels' total_time summed, s; else None")
      .def("to_dict", [](const PySimResult& r) {
        if (r.fleet) return jsonToPython(fleetSimToJson(*r.fleet, r.scenario.get()));
        return jsonToPython(simResultToJson(r.result, r.scenario.get()));
      }, "The same record as `usvplan simulate --json`.");

  m.def(
      "simulate",
      [](const Scenario& scenario, const std::string& global_planner, const py::object& local, std::uint64_t seed,
         std::optional<std::uint64_t> iterations, const py::object& start, const py::object& goal) {
        auto s = std::make_shared<const Scenario>(withOverrides(scenario, start, goal));
        if (!s->fleet.empty()) {
          // A fleet: every vessel its own planners, built by name (a Python callable would have
          // to serve several vessels at once, which it was not written for).
          if (!py::isinstance<py::str>(local))
            throw InputError("", "local", "a fleet's vessels each build their own local planner: give its name");
          FleetSimOptions options;
          options.seed = seed;
          options.global_budget.iterations = iterations;
          PySimResult out;
          out.scenario = s;
          const std::string local_name = local.cast<std::string>();
          {
            py::gil_scoped_release release;
            out.fleet = simulateFleet(*s, global_planner, local_name, options);
          }
          out.result = fleetAsOne(*out.fleet);
          return out;
        }
        auto global = makeGlobalPlanner(global_planner, s->params);
        auto local_planner = localPlannerFor(local, *s);
        SimOptions options;
        options.seed = seed;
        options.global_budget.iterations = iterations;
        PySimResult out;
        out.scenario = s;
        {
          py::gil_scoped_release release;
          out.result = usvplan::simulate(*s, *global, *local_planner, options);
        }
        return out;
      },
      py::arg("scenario"), py::arg("global_planner") = "coc-rrtstar", py::arg("local") = "proposed", py::arg("seed") = 1,
      py::arg("iterations") = py::none(), py::arg("start") = py::none(), py::arg("goal") = py::none(),
      R"doc(Simulates a voyage: global plan, then the local planner every control step, with live traffic and current.

local: a local planner's name (usvplan.local_planners(), or one the scenario defines under
local_planners:), or a Python callable: fn(observation) -> (u, r). The observation is a dict
with t, dt, own {x, y, heading, u, v, r}, ships [{name, radius, x, y, vx, vy}], current (cx, cy)
at the own position, lookahead (x, y) on the global path, goal (x, y), goal_tolerance, path
(N, 2), path_index and vessel {speed, max_yaw_rate, max_accel, max_yaw_accel, radius}; the
callable may return a dict {u, r, note} instead. It runs through the same stages, metrics and
COLREGs judge as the built-in planners (examples/python_local_planner.py).
Returns a SimResult (.trajectory is a structured array with fields t, x, y, heading, u, r).)doc");

  py::class_<PySimulation>(m, "Simulation", R"doc(A simulation stepped from Python, one control cycle per step().

    sim = usvplan.Simulation(s, global_planner="coc-rrtstar", local="proposed", seed=1)
    while not sim.done:
        sim.step()
        print(sim.time, sim.own["x"], sim.own["y"])
    result = sim.result()   # judged: the same SimResult as usvplan.simulate()

local: as in usvplan.simulate (a name or a callable).)doc")
      .def(py::init([](const Scenario& scenario, const std::string& global_planner, const py::object& local,
                       std::uint64_t seed, std::optional<std::uint64_t> iterations) {
             if (!scenario.fleet.empty())
               throw InputError("", "fleet", "usvplan.Simulation steps one vessel; a fleet is sailed by usvplan.simulate");
             auto out = std::make_unique<PySimulation>();
             out->scenario = std::make_shared<const Scenario>(scenario);
             out->global = makeGlobalPlanner(global_planner, out->scenario->params);
             out->local = localPlannerFor(local, *out->scenario);
             SimOptions options;
             options.seed = seed;
             options.global_budget.iterations = iterations;
             py::gil_scoped_release release;
             out->sim = std::make_unique<Simulation>(*out->scenario, *out->global, *out->local, options);
             return out;
           }),
           py::arg("scenario"), py::arg("global_planner") = "coc-rrtstar", py::arg("local") = "proposed",
           py::arg("seed") = 1, py::arg("iterations") = py::none())
      .def("step", [](PySimulation& p) {
        py::gil_scoped_release release;
        p.sim->step();
      }, "One control cycle: replan, sense, decide, advance, monitor collisions, check arrival.")
      .def_property_readonly("done", [](const PySimulation& p) { return p.sim->done(); })
      .def_property_readonly("time", [](const PySimulation& p) { return p.sim->time(); }, "s")
      .def_property_readonly("own", [](const PySimulation& p) { return stateDict(p.sim->own()); },
                             "own state {x, y, heading, u, v, r}")
      .def_property_readonly("ships", [](const PySimulation& p) {
        std::vector<Vec2> pos;
        for (const ShipState& s : p.sim->ships()) pos.push_back(s.position);
        return pointsToArray(pos);
      }, "ship positions now, (N, 2)")
      .def_property_readonly("route", [](const PySimulation& p) { return pointsToArray(p.sim->route()); },
                             "the global route being followed, (N, 2)")
      .def("result", [](PySimulation& p) {
        PySimResult out;
        out.scenario = p.scenario;
        py::gil_scoped_release release;
        while (!p.sim->done()) p.sim->step();
        out.result = p.sim->finish();
        return out;
      }, "Runs to the end if needed, judges the encounters and returns the SimResult.");

  m.def("parameters", [] {
    py::list out;
    for (const ParamInfo* p : allParameters()) {
      py::dict d;
      d["name"] = p->name;
      d["group"] = p->group;
      d["type"] = p->integer() ? "count" : "real";
      d["default"] = p->default_value;
      d["unit"] = p->unit;
      d["min"] = p->min;
      d["max"] = p->max;
      d["doc"] = p->doc;
      out.append(d);
    }
    return out;
  }, "Every parameter a scenario's planner: block may set: dicts of name, group, type, default, unit, min, max, doc.");

  m.def(
      "leg_time",
      [](const Scenario& s, const py::object& a, const py::object& b, double t0) {
        return legTime(*s.current, toVec2(a, "a"), toVec2(b, "b"), s.vessel.speed, t0);
      },
      py::arg("scenario"), py::arg("a"), py::arg("b"), py::arg("t0") = 0.0,
      "Sailing time (s, eq. 6) of the straight leg a -> b starting at t0, holding the track in the current; inf when infeasible.");

  m.def("global_planners", &globalPlannerNames, "Names accepted by plan(planner=...).");
  m.def("local_planners", &localPlannerNames, "Names accepted by simulate(local=...).");
}
