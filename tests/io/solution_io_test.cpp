#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_support.hpp"
#include "tspcn/io.hpp"
#include "tspcn/solve.hpp"

namespace tspcn {
namespace {

SolveResult small_result(const Instance& inst) {
  SolveOptions o;
  o.time_limit = 0;
  o.max_iterations = 20;
  return solve(inst, o);
}

TEST(SolutionJson, HoldsEveryTargetWithFullPrecision) {
  const Instance inst = read_instance(testing::data_path("good/native.csv"));
  const SolveResult r = small_result(inst);
  std::stringstream out;
  write_solution_json(out, inst, r, {"native.csv", std::nullopt, false});
  const auto doc = nlohmann::json::parse(out.str());
  EXPECT_DOUBLE_EQ(doc["length"].get<double>(), r.tour.length);
  ASSERT_EQ(doc["tour"].size(), inst.size());
  for (std::size_t k = 0; k < inst.size(); ++k) {
    EXPECT_EQ(doc["tour"][k]["id"].get<int>(), r.tour.order[k]);
    EXPECT_EQ(doc["tour"][k]["x"].get<double>(), r.tour.points[k].x);  // round trip exact
    EXPECT_FALSE(doc["tour"][k].contains("z"));
  }
  EXPECT_EQ(doc["status"], r.status);
  EXPECT_EQ(doc["method"], "heuristic");
  EXPECT_TRUE(doc.contains("lower_bound"));
}

TEST(SolutionJson, ThreeDimensionsWriteZ) {
  ReadOptions o;
  o.three_d = true;
  const Instance inst = read_instance(testing::data_path("good/native_3d.csv"), o);
  std::stringstream out;
  write_solution_json(out, inst, small_result(inst), {"native_3d.csv", std::nullopt, false});
  const auto doc = nlohmann::json::parse(out.str());
  EXPECT_TRUE(doc["tour"][0].contains("z"));
}

TEST(SolutionJson, ReadsBackWhatItWrote) {
  const Instance inst = read_instance(testing::shared_path("benchmarks/mennell/team1_100.cetsp"));
  const SolveResult r = small_result(inst);
  const std::string path = ::testing::TempDir() + "/tspcn_roundtrip.json";
  write_solution_json(path, inst, r, {"team1_100.cetsp", std::nullopt, false});
  const Tour back = read_solution_json(path, inst);
  EXPECT_EQ(back.order, r.tour.order);
  for (std::size_t k = 0; k < back.points.size(); ++k) EXPECT_EQ(back.points[k], r.tour.points[k]);
  EXPECT_DOUBLE_EQ(back.length, r.tour.length);
}

TEST(SolutionJson, RejectsATourMissingTargets) {
  const Instance inst = read_instance(testing::data_path("good/native.csv"));
  const std::string path = ::testing::TempDir() + "/tspcn_short.json";
  std::ofstream(path) << R"({"length": 1, "tour": [{"id": 0, "x": 0, "y": 0}]})";
  EXPECT_THROW(read_solution_json(path, inst), InputError);
  std::ofstream(path) << "not json";
  EXPECT_THROW(read_solution_json(path, inst), InputError);
}

TEST(Svg, DrawsDisksTourAndDepot) {
  const Instance inst = read_instance(testing::data_path("good/native.csv"));
  const SolveResult r = small_result(inst);
  std::stringstream out;
  write_svg(out, inst, r.tour, "a <title> & more");
  const std::string svg = out.str();
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("<polygon"), std::string::npos);
  EXPECT_NE(svg.find("&lt;title&gt; &amp; more"), std::string::npos);
  EXPECT_NE(svg.find("#f5a623"), std::string::npos);  // the depot marker
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

}  // namespace
}  // namespace tspcn
