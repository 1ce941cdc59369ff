#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "test_support.hpp"
#include "tspcn/problem.hpp"

namespace tspcn {
namespace {

Problem parse(const std::string& text) {
  std::istringstream in(text);
  return read_problem(in, "p.json");
}

// The message of the InputError that reading `text` throws ("" when it reads).
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ProblemReader, ReadsEveryShapeAndTheDepot) {
  const Problem p = parse(R"({
    "dimension": 2,
    "depot": [0, 0],
    "targets": [
      {"type": "disk", "center": [1, 2], "radius": 0.5},
      {"type": "point", "at": [3, 4]},
      {"type": "polygon", "vertices": [[5, 5], [6, 5], [6, 6]]}
    ]})");
  ASSERT_EQ(p.instance.size(), 4u);
  EXPECT_TRUE(p.instance.has_depot());
  EXPECT_EQ(p.target_id(1), 0);
  EXPECT_EQ(p.instance[1].shape().type(), "disk");
  EXPECT_EQ(p.instance[2].shape().type(), "point");
  EXPECT_EQ(p.instance[3].shape().type(), "polygon");
  EXPECT_FALSE(p.plane_z.has_value());
}

TEST(ProblemReader, CutsConesByTheEnvelopeAndHoldsAPlane) {
  const std::string cone =
      R"({"type": "cone", "apex": [0, 0, 0], "axis": [0, 0, 2], "half_angle": 30, "range": 10})";
  const Problem cut =
      parse(R"({"dimension": 3, "envelope": {"z_min": 2, "z_max": 5}, "targets": [)" + cone + "]}");
  EXPECT_EQ(cut.instance.dimension(), 3);
  EXPECT_LE(cut.instance[0].shape().bounds().hi.z, 5.0);
  EXPECT_GE(cut.instance[0].shape().bounds().lo.z, 2.0);
  // z_min = z_max = h: the plane's section, a disk of radius h tan(30 degrees).
  const Problem held =
      parse(R"({"dimension": 3, "envelope": {"z_min": 4, "z_max": 4}, "targets": [)" + cone + "]}");
  EXPECT_EQ(held.instance.dimension(), 2);
  ASSERT_TRUE(held.plane_z.has_value());
  EXPECT_NEAR(tspcn::testing::radius(held.instance[0]), 4 * std::tan(M_PI / 6), 1e-12);
  EXPECT_EQ(held.stop({1, 2, 0}).z, 4.0);
}

TEST(ProblemReader, ErrorsNameTheFileTheLineAndTheTarget) {
  EXPECT_EQ(error_of("{\"dimension\": 2,\n \"targets\": [\n {\"type\": \"disk\", \"center\": [0, "
                     "0], \"radius\": 1},\n {\"type\": \"disk\", \"center\": [0, 0], \"radius\": "
                     "-1}]}"),
            "p.json:4: target 1: a negative radius");
  EXPECT_EQ(error_of("{\"dimension\": 2,\n \"colour\": 1, \"targets\": []}"),
            "p.json:2: unknown key 'colour'");
  EXPECT_EQ(error_of("{\"dimension\": 2,\n \"targets\": [\n {\"type\": \"disk\", \"centre\": [0, "
                     "0], \"radius\": 1}]}"),
            "p.json:3: target 0: unknown key 'centre' for a disk");
  EXPECT_NE(error_of("{\"dimension\": 2, \"targets\": [}").find("p.json:1: not valid JSON"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"dimension": 4, "targets": []})").find("must be 2 or 3"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"dimension": 2, "targets": [{"type": "ball", "center": [0, 0, 0],
            "radius": 1}]})")
                .find("a ball belongs to a problem of dimension 3"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"dimension": 2, "targets": [{"type": "blob"}]})").find("unknown target"),
            std::string::npos);
  EXPECT_NE(
      error_of(R"({"dimension": 2, "targets": [{"type": "disk", "center": [0], "radius": 1}]})")
          .find("'center' must be an array of 2 numbers"),
      std::string::npos);
  EXPECT_NE(error_of(R"({"dimension": 3, "envelope": {"z_min": 5, "z_max": 1},
            "targets": [{"type": "point", "at": [0, 0, 0]}]})")
                .find("z_min is above"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"dimension": 2, "depot": [0, 0], "closed": false,
            "targets": [{"type": "point", "at": [0, 0]}]})")
                .find("a depot with"),
            std::string::npos);
}

TEST(ProblemReader, AcceptsAUtf8ByteOrderMark) {
  const Problem p = parse(
      "\xEF\xBB\xBF{\"dimension\": 2, \"targets\": [{\"type\": \"disk\", "
      "\"center\": [0, 0], \"radius\": 1}, {\"type\": \"disk\", \"center\": [5, 0], \"radius\": "
      "1}]}");
  EXPECT_EQ(p.instance.disk_count(), 2u);
  const std::string path = ::testing::TempDir() + "bom_problem.json";
  std::ofstream(path) << "\xEF\xBB\xBF {}";
  EXPECT_TRUE(is_problem_json(path));
}

TEST(ProblemReader, ReadsTheRoute) {
  const std::string t = R"("targets": [{"type": "disk", "center": [1, 1], "radius": 1},
                                       {"type": "point", "at": [4, 0]}])";
  const Problem both = parse(R"({"dimension": 2, "start": [0, 0], "end": [9, 9], )" + t + "}");
  ASSERT_EQ(both.instance.size(), 4u);  // start, the two targets, end: no free-end node
  EXPECT_EQ(both.instance[0].role, Target::Role::kStart);
  EXPECT_EQ(both.instance[3].role, Target::Role::kEnd);
  EXPECT_EQ(both.instance.route().start(), 0);
  EXPECT_EQ(both.instance.route().end(), 3);
  EXPECT_EQ(both.instance.route().free_node(), -1);
  EXPECT_EQ(both.target_id(1), 0);
  const Problem start = parse(R"({"dimension": 2, "start": [0, 0], )" + t + "}");
  ASSERT_EQ(start.instance.size(), 4u);  // start, the targets, F
  EXPECT_EQ(start.instance[3].role, Target::Role::kFree);
  EXPECT_EQ(start.instance.route().free_node(), 3);
  EXPECT_EQ(start.instance.disk_count(), 2u);
  const Problem end = parse(R"({"dimension": 2, "end": [9, 9], )" + t + "}");
  EXPECT_EQ(end.instance.route().start(), -1);
  EXPECT_EQ(end.instance.route().end(), 2);
  EXPECT_EQ(end.target_id(0), 0);
  const Problem free = parse(R"({"dimension": 2, "closed": false, )" + t + "}");
  EXPECT_FALSE(free.instance.route().closed());
  EXPECT_EQ(free.instance.route().free_node(), 2);
  EXPECT_TRUE(parse(R"({"dimension": 2, "closed": true, )" + t + "}").instance.route().closed());
  EXPECT_NE(error_of(R"({"dimension": 2, "closed": true, "start": [0, 0], )" + t + "}")
                .find("a closed route needs a depot"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"dimension": 2, "depot": [0, 0], "end": [0, 0], )" + t + "}")
                .find("a depot and a start or end"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"dimension": 2, "start": [0], )" + t + "}").find("'start'"),
            std::string::npos);
}

TEST(ProblemReader, SeveralVehiclesNeedNoRouteEnd) {
  const std::string t = R"("targets": [{"type": "disk", "center": [1, 1], "radius": 1}])";
  // Several vehicles on cycles without a depot, or on paths free at both ends.
  EXPECT_EQ(error_of("{\"dimension\": 2, \"vehicles\": 2, " + t + "}"), "");
  EXPECT_EQ(error_of("{\"dimension\": 2, \"vehicles\": 2, \"closed\": false, " + t + "}"), "");
  // One vehicle and either objective is the problem tspcn solves.
  EXPECT_EQ(error_of("{\"dimension\": 2, \"vehicles\": 1, \"objective\": \"max\", " + t + "}"), "");
}

TEST(ProblemReader, TheTimingIsReadByInstanceId) {
  std::istringstream in(R"({"dimension": 2, "depot": [0, 0], "speed": 2.5, "horizon": 90,
      "targets": [{"type": "disk", "center": [1, 1], "radius": 1},
                  {"type": "disk", "center": [5, 1], "radius": 1, "window": [3, 7], "service": 2}]})");
  const Problem p = read_problem(in, "timed.json");
  const Timing& timing = p.fleet.timing;
  EXPECT_EQ(timing.speed, 2.5);
  EXPECT_EQ(timing.horizon, 90.0);
  ASSERT_EQ(timing.earliest.size(), p.instance.size());
  EXPECT_TRUE(p.fleet.active());  // the fleet search schedules it
  const int second = p.instance_id(1);
  EXPECT_EQ(timing.earliest[second], 3.0);
  EXPECT_EQ(timing.latest[second], 7.0);
  EXPECT_EQ(timing.service[second], 2.0);
  EXPECT_EQ(timing.earliest[p.instance_id(0)], 0.0);
  EXPECT_TRUE(std::isinf(timing.latest[p.instance_id(0)]));
  EXPECT_EQ(timing.service[0], 0.0);  // the depot
}

TEST(ProblemReader, ServiceTimesAloneChangeNothing) {
  std::istringstream in(R"({"dimension": 2, "depot": [0, 0],
      "targets": [{"type": "disk", "center": [1, 1], "radius": 1, "service": 4}]})");
  const Problem p = read_problem(in, "service.json");
  EXPECT_FALSE(p.fleet.timing.active());
  EXPECT_FALSE(p.fleet.active());
}

TEST(ProblemReader, BadTimingIsAnErrorNamingTheLine) {
  const std::string disk = R"({"type": "disk", "center": [1, 1], "radius": 1)";
  for (const std::string& bad :
       {std::string(R"("speed": 0,)"), std::string(R"("speed": -1,)"),
        std::string(R"("speed": "fast",)"), std::string(R"("horizon": -1,)")}) {
    const std::string e =
        error_of("{\"dimension\": 2, \"depot\": [0, 0], " + bad + "\"targets\": [" + disk + "}]}");
    EXPECT_NE(e.find("p.json:1:"), std::string::npos) << bad << ": " << e;
  }
  for (const std::string& bad :
       {std::string(R"(, "window": [5, 3])"), std::string(R"(, "window": [1])"),
        std::string(R"(, "window": 4)"), std::string(R"(, "window": [0, "x"])"),
        std::string(R"(, "service": -2)"), std::string(R"(, "service": [1])")}) {
    const std::string e =
        error_of("{\"dimension\": 2, \"depot\": [0, 0],\n\"targets\": [\n" + disk + bad + "}]}");
    EXPECT_NE(e.find("p.json:3: target 0"), std::string::npos) << bad << ": " << e;
  }
  // A cycle without a depot has no first stop to time from; a path does (free start: time 0).
  EXPECT_NE(error_of(R"({"dimension": 2, "horizon": 5, "targets": [)" + disk + "}]}")
                .find("need a depot or a start"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"dimension": 2, "targets": [)" + disk + R"(, "window": [0, 1]}]})")
                .find("need a depot or a start"),
            std::string::npos);
  EXPECT_EQ(
      error_of(R"({"dimension": 2, "closed": false, "horizon": 5, "targets": [)" + disk + "}]}"),
      "");
}

TEST(ProblemReader, TheFleetIsRead) {
  const std::string t = R"("targets": [{"type": "disk", "center": [1, 1], "radius": 1}])";
  std::istringstream in(R"({"dimension": 2, "depot": [0, 0], "vehicles": 3, "objective": "max",
      "max_route_length": 12.5, )" +
                        t + "}");
  const Problem p = read_problem(in, "fleet.json");
  EXPECT_EQ(p.fleet.vehicles, 3);
  EXPECT_EQ(p.fleet.objective, "max");
  EXPECT_EQ(p.fleet.max_route_length, 12.5);
  for (const char* bad : {R"("vehicles": 0,)", R"("vehicles": 2.5,)", R"("max_route_length": 0,)",
                          R"("max_route_length": -3,)", R"("objective": "min",)"})
    EXPECT_NE(error_of("{\"dimension\": 2, \"depot\": [0, 0], " + std::string(bad) + t + "}")
                  .find("p.json:1:"),
              std::string::npos)
        << bad;
}

}  // namespace
}  // namespace tspcn

namespace tspcn {
namespace {

// Random byte edits of a real problem file: every one either reads or throws InputError (no
// other exception, no crash; under the sanitizers no undefined behaviour either).
TEST(ProblemReader, MutatedFilesReadOrFailCleanly) {
  std::ifstream in(tspcn::testing::shared_path("benchmarks/problems/cones/car_door_25_skin.json"));
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  // A smaller file: the first four targets.
  std::size_t cut = 0;
  for (int k = 0; k < 5; ++k) cut = text.find("\"type\"", cut + 1);
  const std::size_t brace = text.rfind('{', cut);
  text = text.substr(0, text.rfind(',', brace)) + "]}";
  ASSERT_NO_THROW(parse(text));
  std::mt19937 rng(5);
  const std::string alphabet = "{}[]\",:0123456789.-+eE \ntruefalsnul";
  int read = 0, refused = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::string m = text;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % m.size();
      switch (rng() % 3) {
        case 0:
          m[at] = alphabet[rng() % alphabet.size()];
          break;
        case 1:
          m.erase(at, 1 + rng() % 8);
          break;
        default:
          m.insert(at, 1, alphabet[rng() % alphabet.size()]);
      }
    }
    try {
      const Problem p = parse(m);
      EXPECT_GE(p.instance.size(), 1u);
      ++read;
    } catch (const InputError& err) {
      EXPECT_EQ(std::string(err.what()).rfind("p.json:", 0), 0u) << err.what();
      ++refused;
    }
  }
  EXPECT_GT(refused, 1000);
  EXPECT_GT(read, 20);
}

}  // namespace
}  // namespace tspcn
