// Pictures and the replay page (docs/pictures.md), on a small scenario and hand-made results:
// the tests do not depend on any planner or on the simulator.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "usvplan/core/error.hpp"
#include "usvplan/report/canvas.hpp"
#include "usvplan/report/plot.hpp"
#include "usvplan/report/sim_plot.hpp"

namespace usvplan {
namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Centroid (-60, 60): clear of every path, track and ship drawn below.
const Polygon kIsland{{-80, 40}, {-40, 40}, {-40, 80}, {-80, 80}};

EncounterRecord encounter(std::string ship, double cpa, double t_cpa, bool compliant) {
  EncounterRecord e;
  e.ship = std::move(ship);
  e.type = "crossing-give-way";
  e.cpa = cpa;
  e.t_cpa = t_cpa;
  e.side = "starboard";
  e.compliant = compliant;
  if (!compliant) e.reason = "turned to port";
  return e;
}

Scenario smallScenario() {
  Scenario s;
  s.name = "unit-scene";
  s.description = "pictures test";
  s.bounds = {{-200, -200}, {200, 200}};
  s.start = {{-180, -180}, kPi / 4};
  s.goal = {{180, 180}, 10};
  s.current = std::make_shared<EddyField>(std::vector<Eddy>{Eddy{{60, 60}, {300, 300}, 40}});
  s.setIslands({kIsland}, 1.3);
  s.ships.push_back(Ship{"TS1", 5.0, ShipTrack::constantVelocity({150, -150}, {-3, 3})});
  return s;
}

std::vector<PlanResult> plans() {
  PlanResult a;
  a.planner = "astar";
  a.feasible = true;
  a.path = {{-180, -180}, {0, -120}, {120, 60}, {180, 180}};
  a.path_length = 560.3;
  a.sailing_time = 61.25;
  a.compute_time = 0.12;
  a.iterations = 4000;
  PlanResult b = a;
  b.planner = "coc-rrtstar";
  b.path = {{-180, -180}, {-140, 0}, {0, 150}, {180, 180}};
  b.sailing_time = 55.5;
  b.tree = {{{-180, -180}, {-150, -120}}, {{-150, -120}, {-120, 0}}, {{-120, 0}, {-60, 90}}};
  PlanResult c;
  c.planner = "rrt";
  c.feasible = false;
  c.sailing_time = kInf;
  c.path_length = kInf;
  c.message = "iteration budget spent";
  return {a, b, c};
}

/// Own ship sails a straight line from start to goal at 10 m/s, 0.1 s steps.
SimResult simResult(const Scenario& s) {
  SimResult r;
  r.global_planner = "astar";
  r.local_planner = "none";
  r.seed = 7;
  const Vec2 a = s.start.position, b = s.goal.position;
  const double len = distance(a, b), T = len / 10.0;
  for (int k = 0; k * 0.1 <= T + 1e-9; ++k) {
    const double t = k * 0.1;
    const Vec2 p = a + (b - a) * (t / T);
    r.trajectory.push_back({t, p.x, p.y, kPi / 4, 10.0, 0.0});
  }
  r.reached_goal = true;
  r.sailing_time = r.trajectory.back().t;
  r.path_length = len;
  r.global_paths = {{a, b}, {a + (b - a) * 0.5, b}};
  r.replans = 1;
  // TS1 sails from (150, -150) along (-3, 3): it crosses the diagonal at the origin at t = 50 s,
  // when own ship is at (-180 + 7.07 * 50 ...); record a plausible CPA and a collision.
  r.encounters.push_back(encounter("TS1", 12.5, 25.0, false));
  r.collision_events.push_back({30.0, "TS1", true, {10, 10}});
  r.collisions = 1;
  r.closest_ship_distance = {{"TS1", 12.5}};
  return r;
}

fs::path tempFile(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "usvplan-test-plot";
  fs::create_directories(dir);
  return dir / name;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A small XML well-formedness check: every tag closes in order, attribute quotes pair up,
/// one root element. Returns an empty string when well formed, else what is wrong.
std::string xmlProblem(const std::string& xml) {
  std::vector<std::string> stack;
  int roots = 0;
  std::size_t i = 0;
  while ((i = xml.find('<', i)) != std::string::npos) {
    if (xml.compare(i, 4, "<!--") == 0) {
      const auto e = xml.find("-->", i);
      if (e == std::string::npos) return "unterminated comment";
      i = e + 3;
      continue;
    }
    if (xml.compare(i, 2, "<?") == 0) {
      const auto e = xml.find("?>", i);
      if (e == std::string::npos) return "unterminated processing instruction";
      i = e + 2;
      continue;
    }
    // Find the tag's end outside quotes.
    std::size_t j = i + 1;
    char quote = 0;
    for (; j < xml.size(); ++j) {
      if (quote) {
        if (xml[j] == quote) quote = 0;
      } else if (xml[j] == '"' || xml[j] == '\'') {
        quote = xml[j];
      } else if (xml[j] == '<') {
        return "'<' inside a tag at " + std::to_string(j);
      } else if (xml[j] == '>') {
        break;
      }
    }
    if (j >= xml.size()) return "unterminated tag at " + std::to_string(i);
    const std::string tag = xml.substr(i + 1, j - i - 1);
    if (tag.empty()) return "empty tag";
    if (tag[0] == '/') {
      const std::string name = tag.substr(1, tag.find_first_of(" \t\n") - 1);
      if (stack.empty() || stack.back() != name) return "</" + name + "> closes " + (stack.empty() ? "nothing" : stack.back());
      stack.pop_back();
    } else {
      const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
      if (stack.empty()) ++roots;
      if (tag.back() != '/') stack.push_back(name);
    }
    i = j + 1;
  }
  if (!stack.empty()) return "unclosed <" + stack.back() + ">";
  if (roots != 1) return std::to_string(roots) + " root elements";
  return {};
}

bool haveXmllint() { return std::system("command -v xmllint > /dev/null 2>&1") == 0; }

void expectWellFormedSvg(const fs::path& file) {
  const std::string svg = readAll(file);
  ASSERT_FALSE(svg.empty());
  EXPECT_EQ(xmlProblem(svg), "") << file;
  if (haveXmllint()) {
    EXPECT_EQ(std::system(("xmllint --noout '" + file.string() + "'").c_str()), 0) << file;
  }
}

double colourDistance(const Rgba& a, const Rgba& b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

TEST(PlotColours, ViridisAndPlasmaEndsAreMatplotlibs) {
  EXPECT_EQ(cssHex(viridis(0.0)), "#440154");
  EXPECT_EQ(cssHex(viridis(1.0)), "#fde725");
  EXPECT_EQ(cssHex(viridis(0.5)), "#21918c");
  EXPECT_EQ(cssHex(viridis(-3.0)), "#440154");  // clamped
  EXPECT_EQ(cssHex(viridis(std::nan(""))), "#440154");
  EXPECT_EQ(cssHex(plasma(1.0)), "#f0f921");
}

TEST(PlotNumbers, NiceStepsAndInfinity) {
  EXPECT_DOUBLE_EQ(niceStep(1000, 5), 200);
  EXPECT_DOUBLE_EQ(niceStep(6.5, 5), 1);
  EXPECT_DOUBLE_EQ(niceCeil(6.5), 7);
  EXPECT_DOUBLE_EQ(niceCeil(0.37), 0.4);
  EXPECT_EQ(formatNumber(kInf, 1), "\u221e");
  EXPECT_EQ(formatNumber(-0.01, 1), "0.0");
  EXPECT_EQ(formatNumber(12.345, 1), "12.3");
}

TEST(PlotLayout, NorthIsUpAndBoundsFitTheMapBox) {
  PictureOptions o;
  const MapLayout L({{-200, -200}, {200, 200}}, o);
  EXPECT_EQ(L.width(), o.map_size + o.legend_width);
  EXPECT_EQ(L.height(), o.map_size);
  const Vec2 sw = L.toPixel({-200, -200}), ne = L.toPixel({200, 200});
  EXPECT_LT(ne.y, sw.y);  // north is up
  EXPECT_GT(ne.x, sw.x);
  EXPECT_NEAR(sw.x, L.mapBox().x, 1e-9);
  EXPECT_NEAR(sw.y, L.mapBox().y + L.mapBox().h, 1e-9);
  const Vec2 back = L.toWorld(L.toPixel({12.5, -33}));
  EXPECT_NEAR(back.x, 12.5, 1e-9);
  EXPECT_NEAR(back.y, -33, 1e-9);
  EXPECT_THROW(MapLayout({{0, 0}, {0, 10}}, o), InputError);
}

TEST(PlotPictures, PlanSvgIsWellFormedAndHasItsLayers) {
  const Scenario s = smallScenario();
  const fs::path svg = tempFile("plan.svg");
  drawPlanPictures(s, plans(), svg.string(), "");
  expectWellFormedSvg(svg);
  const std::string text = readAll(svg);
  for (const char* id : {"current", "tree", "inflated", "islands", "paths", "markers", "decorations", "title", "legend"})
    EXPECT_NE(text.find(std::string("<g id=\"") + id + "\">"), std::string::npos) << id;
  // The marker squares that delimit layers are all gone.
  EXPECT_EQ(text.find("fill:rgb(100%,100%,100%);fill-opacity:1;\" d=\"M 0 0 L 0.015625"), std::string::npos);
}

TEST(PlotPictures, SimulationSvgIsWellFormedAndHasItsLayers) {
  const Scenario s = smallScenario();
  const fs::path svg = tempFile("sim.svg");
  drawSimulationPictures(s, simResult(s), svg.string(), "");
  expectWellFormedSvg(svg);
  const std::string text = readAll(svg);
  for (const char* id : {"current", "islands", "inflated", "paths", "ships", "track", "encounters", "legend"})
    EXPECT_NE(text.find(std::string("<g id=\"") + id + "\">"), std::string::npos) << id;
  // The legend group holds drawing (glyphs), not an empty shell.
  const auto legend = text.find("<g id=\"legend\">");
  ASSERT_NE(legend, std::string::npos);
  EXPECT_NE(text.find("<use xlink:href=\"#glyph", legend), std::string::npos);
}

TEST(PlotPictures, PngHasTheAskedSizeAndSandWhereTheIslandIs) {
  const Scenario s = smallScenario();
  PictureOptions o;
  o.map_size = 640;
  o.legend_width = 300;
  const fs::path png = tempFile("plan.png");
  drawPlanPictures(s, plans(), "", png.string(), o);
  const Raster img = readPng(png.string());
  EXPECT_EQ(img.width, 940);
  EXPECT_EQ(img.height, 640);
  const MapLayout L(s.bounds, o);
  const Vec2 inside = L.toPixel(polygonCentroid(kIsland));
  const Rgba island = img.at(static_cast<int>(inside.x), static_cast<int>(inside.y));
  EXPECT_LT(colourDistance(island, palette::kIslandFill), 2.5 / 255) << cssHex(island);
  // Open water (no island, no path) shows the current's colour map, not sand.
  const Vec2 water = L.toPixel({100, -160});
  const Rgba sea = img.at(static_cast<int>(water.x), static_cast<int>(water.y));
  EXPECT_GT(colourDistance(sea, palette::kIslandFill), 0.1) << cssHex(sea);
}

TEST(PlotPictures, DefaultPngIs1200PlusLegend) {
  const Scenario s = smallScenario();
  const fs::path png = tempFile("sim.png");
  drawSimulationPictures(s, simResult(s), "", png.string());
  const Raster img = readPng(png.string());
  EXPECT_EQ(img.width, 1200 + PictureOptions{}.legend_width);
  EXPECT_EQ(img.height, 1200);
  const MapLayout L(s.bounds, PictureOptions{});
  const Vec2 inside = L.toPixel(polygonCentroid(kIsland));
  EXPECT_LT(colourDistance(img.at(static_cast<int>(inside.x), static_cast<int>(inside.y)), palette::kIslandFill), 2.5 / 255);
}

TEST(PlotPictures, InfiniteTimesAndEmptyRunsStillDraw) {
  Scenario s = smallScenario();
  s.current = std::make_shared<UniformField>(Vec2{0, 0});  // calm water: no colour map
  PlanResult none;
  none.planner = "rrtstar";
  none.sailing_time = kInf;
  none.path_length = std::nan("");
  none.path = {{-180, -180}, {kInf, 0}, {180, 180}};  // a non-finite vertex must not break the drawing
  SimResult r;
  r.sailing_time = kInf;
  r.path_length = kInf;
  r.encounters.push_back(encounter("TS1", kInf, kInf, true));
  r.encounters.push_back(encounter("nobody", 3, 4, true));
  const fs::path a = tempFile("inf-plan.svg"), b = tempFile("inf-sim.svg"), c = tempFile("inf-sim.png"),
                 d = tempFile("inf.html");
  EXPECT_NO_THROW(drawPlanPictures(s, {none}, a.string(), ""));
  EXPECT_NO_THROW(drawSimulationPictures(s, r, b.string(), c.string()));
  EXPECT_NO_THROW(writeReplayHtml(s, r, d.string()));
  expectWellFormedSvg(a);
  expectWellFormedSvg(b);
  EXPECT_EQ(readPng(c.string()).height, 1200);
  const std::string html = readAll(d);
  EXPECT_NE(html.find("\"sailing_time\":null"), std::string::npos);
}

TEST(PlotPictures, UnwritableFileIsAnInputErrorNamingIt) {
  const Scenario s = smallScenario();
  const std::string bad = "/nonexistent-dir/x/plan.png";
  try {
    drawPlanPictures(s, plans(), "", bad);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  EXPECT_THROW(writeReplayHtml(s, simResult(s), "/nonexistent-dir/x/r.html"), InputError);
}

TEST(PlotPictures, InvalidUtf8InNamesIsReplacedNotFatal) {
  Scenario s = smallScenario();
  s.name = "bad\xff\xfename";
  s.ships[0].name = "T\xc0S";
  const fs::path svg = tempFile("utf8.svg"), html = tempFile("utf8.html");
  EXPECT_NO_THROW(drawSimulationPictures(s, simResult(s), svg.string(), ""));
  expectWellFormedSvg(svg);
  EXPECT_NO_THROW(writeReplayHtml(s, simResult(s), html.string()));
}

nlohmann::json replayJson(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"replay-data\">";
  const auto a = html.find(open);
  const auto b = html.find("</script>", a);
  if (a == std::string::npos || b == std::string::npos) return nullptr;
  return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
}

TEST(PlotReplay, SelfContainedPageWithTheRunEmbedded) {
  Scenario s = smallScenario();
  s.description = "see https://example.org </script><!-- for more";  // must not leak into the page as such
  const SimResult r = simResult(s);
  const fs::path file = tempFile("replay.html");
  writeReplayHtml(s, r, file.string());
  const std::string html = readAll(file);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);   // no external script or image
  EXPECT_EQ(html.find("<link rel=\"stylesheet\""), std::string::npos);
  EXPECT_NE(html.find("<input type=\"range\" id=\"time\""), std::string::npos);
  EXPECT_NE(html.find("window.replay"), std::string::npos);
  EXPECT_NE(html.find("<canvas"), std::string::npos);
  const auto d = replayJson(html);
  ASSERT_TRUE(d.is_object());
  EXPECT_EQ(d["description"], s.description);  // the escapes round-trip
  EXPECT_NEAR(d["duration"].get<double>(), r.trajectory.back().t, 1e-3);
  EXPECT_EQ(d["own"]["t"].size(), r.trajectory.size());
  EXPECT_EQ(d["own"]["sog"].size(), r.trajectory.size() - 1);
  EXPECT_NEAR(d["own"]["sog"][5].get<double>(), 10.0, 0.05);  // straight line at 10 m/s
  ASSERT_EQ(d["ships"].size(), 1u);
  const auto& ship = d["ships"][0];
  const double dur = d["duration"].get<double>();
  EXPECT_EQ(ship["x"].size(), static_cast<std::size_t>(std::ceil(dur / 0.5 - 1e-9)) + 1);
  EXPECT_NEAR(ship["x"][2].get<double>(), 150 - 3 * 1.0, 1e-2);  // t = 1 s
  EXPECT_NEAR(ship["heading"][0].get<double>(), std::atan2(3, -3), 1e-3);
  // Steady field: one snapshot. The eddy's speed at a grid point matches the field.
  ASSERT_TRUE(d["current"].is_object());
  EXPECT_EQ(d["current"]["times"].size(), 1u);
  const auto& c = d["current"];
  const Vec2 p{c["x0"].get<double>(), c["y0"].get<double>()};
  EXPECT_NEAR(c["u"][0][0].get<double>(), s.current->at(p, 0).x, 2e-3);
  EXPECT_EQ(d["encounters"][0]["ship"], "TS1");
  EXPECT_TRUE(d["encounters"][0]["own"].is_array());
  EXPECT_FALSE(d["metrics"]["reached_goal"].is_null());
  // The browser test (scripts/browser-test.sh) replays this page when told where to keep it.
  if (const char* keep = std::getenv("USVPLAN_KEEP_REPLAY")) {
    fs::copy_file(file, keep, fs::copy_options::overwrite_existing);
  }
}

TEST(PlotReplay, TimeVaryingCurrentIsSnapshottedEveryFiveSeconds) {
  Scenario s = smallScenario();
  const CurrentVariation v{.center_jitter = 10, .peak_lo = 1, .peak_hi = 7, .period = 5, .seed = 3};
  s.current = std::make_shared<TimeVaryingEddyField>(std::vector<Eddy>{Eddy{{60, 60}, {300, 300}, 40}}, Vec2{}, v);
  const SimResult r = simResult(s);  // ~50.9 s
  const fs::path file = tempFile("replay-tv.html");
  writeReplayHtml(s, r, file.string());
  const auto d = replayJson(readAll(file));
  const auto& c = d["current"];
  ASSERT_TRUE(c.is_object());
  EXPECT_EQ(c["times"].size(), static_cast<std::size_t>(std::floor(r.trajectory.back().t / 5.0)) + 1);
  EXPECT_NE(c["u"][0], c["u"][1]);  // the field changed between epochs
  EXPECT_DOUBLE_EQ(c["times"][1].get<double>(), 5.0);
}

TEST(PlotReplay, ALongRunWithManyShipsAndADetailedShoreStaysSmall) {
  // A 4000 s run with 30 ships and a 2000-vertex shore on a 40 km map: the ships are sampled
  // sparser (at most 60 000 samples in all) and the outlines drawn to 1/5000 of the side (8 m).
  Scenario s = smallScenario();
  s.bounds = {{-20000, -20000}, {20000, 20000}};
  s.goal = {{18000, 18000}, 10};
  Polygon shore;
  for (int i = 0; i < 2000; ++i) {
    const double a = 2 * kPi * i / 2000.0;
    const double r = 5000 + 200 * std::sin(7 * a) + 0.5 * std::sin(900 * a);  // 0.5 m ripples
    shore.push_back({r * std::cos(a), r * std::sin(a)});
  }
  s.setIslands({shore}, 1.0);
  s.ships.clear();
  for (int k = 0; k < 30; ++k)
    s.ships.push_back(Ship{"S" + std::to_string(k), 5.0, ShipTrack::constantVelocity({-15000.0 + 1000 * k, -15000}, {0, 5})});
  SimResult r = simResult(s);
  r.trajectory.back().t = 4000.0;  // the run's duration is its last sample's time
  const fs::path file = tempFile("replay-long.html");
  writeReplayHtml(s, r, file.string());
  const auto d = replayJson(readAll(file));
  const double dt = d["ships"][0]["dt"].get<double>();
  EXPECT_NEAR(dt, 4000.0 * 30 / 60000.0, 1e-9);
  std::size_t samples = 0;
  for (const auto& ship : d["ships"]) samples += ship["x"].size();
  EXPECT_LE(samples, 60000u + 30u);
  EXPECT_NEAR(d["ships"][3]["y"][100].get<double>(), -15000 + 5 * 100 * dt, 1e-2);  // still the ship's track
  // The shore: far fewer vertices, each on the real outline, and none of the shape lost.
  const auto& drawn = d["islands"][0];
  EXPECT_LT(drawn.size(), 1000u);
  EXPECT_GT(drawn.size(), 20u);
  std::vector<Vec2> line;
  for (const auto& q : drawn) line.push_back({q[0].get<double>(), q[1].get<double>()});
  double worst = 0.0;  // every real vertex within the detail of the drawn line
  for (const Vec2& p : shore) {
    double best = kInf;
    for (std::size_t i = 1; i < line.size(); ++i) {
      const Vec2 a = line[i - 1], ab = line[i] - a;
      const double f = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      best = std::min(best, distance(p, a + ab * f));
    }
    worst = std::max(worst, best);
  }
  EXPECT_LE(worst, 8.0 + 0.01);
  EXPECT_GT(worst, 0.4);  // it was simplified, not copied
}

}  // namespace
}  // namespace usvplan
