#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "test_support.hpp"
#include "tspcn/io.hpp"

namespace tspcn {
namespace {

using testing::data_path;
using testing::shared_path;

// Reading `text` as `name` fails with an error that contains `where` ("name:LINE:").
void expect_error_at(const std::string& text, const std::string& name, const std::string& where) {
  std::istringstream in(text);
  try {
    read_instance(in, name);
    FAIL() << "read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
  }
}

TEST(InstanceReader, MennellFileWithDepotComment) {
  const Instance inst = read_instance(shared_path("benchmarks/mennell/team1_100.cetsp"));
  EXPECT_EQ(inst.size(), 101u);
  EXPECT_TRUE(inst.has_depot());
  EXPECT_EQ(inst[0].role, Target::Role::kDepot);
  EXPECT_EQ(tspcn::testing::center(inst[0]), (Point{50, 10, 0}));
  EXPECT_DOUBLE_EQ(tspcn::testing::center(inst[1]).x, 78.214);
  EXPECT_DOUBLE_EQ(tspcn::testing::radius(inst[1]), 9);
  EXPECT_EQ(tspcn::testing::center(inst[1]).z, 0.0);  // z ignored in 2D
}

TEST(InstanceReader, ThreeDimensionsKeepZ) {
  ReadOptions o;
  o.three_d = true;
  const Instance inst = read_instance(shared_path("benchmarks/mennell/team1_100.cetsp"), o);
  EXPECT_EQ(inst.dimension(), 3);
  EXPECT_DOUBLE_EQ(tspcn::testing::center(inst[1]).z, 18.292);
}

TEST(InstanceReader, RadiusOverrideAndNoDepot) {
  ReadOptions o;
  o.radius = 3.899;
  o.no_depot = true;
  const Instance inst = read_instance(shared_path("benchmarks/mennell/kroD100.cetsp"), o);
  EXPECT_EQ(inst.size(), 99u);
  EXPECT_FALSE(inst.has_depot());
  for (const Target& t : inst.targets()) EXPECT_EQ(tspcn::testing::radius(t), 3.899);
}

TEST(InstanceReader, CrlfLinesAndBlankLines) {
  const Instance inst = read_instance(data_path("good/crlf_depot.cetsp"));
  ASSERT_EQ(inst.size(), 3u);
  EXPECT_TRUE(inst.has_depot());
  EXPECT_DOUBLE_EQ(tspcn::testing::center(inst[2]).x, 3);
  EXPECT_DOUBLE_EQ(tspcn::testing::radius(inst[2]), 0.5);
}

TEST(InstanceReader, TabsFourColumnsNoDepot) {
  const Instance inst = read_instance(data_path("good/tabs_no_depot.cetsp"));
  ASSERT_EQ(inst.size(), 2u);
  EXPECT_FALSE(inst.has_depot());
  EXPECT_DOUBLE_EQ(tspcn::testing::radius(inst[1]), 2);
}

TEST(InstanceReader, BehdaniFirstLineIsDepot) {
  ReadOptions o;
  o.radius = 0.5;
  const Instance inst = read_instance(data_path("good/behdani.txt"), o);
  ASSERT_EQ(inst.size(), 3u);
  EXPECT_EQ(inst[0].role, Target::Role::kDepot);
  EXPECT_EQ(tspcn::testing::radius(inst[1]), 0.5);
  o.no_depot = true;
  EXPECT_EQ(read_instance(data_path("good/behdani.txt"), o).size(), 2u);
}

TEST(InstanceReader, BehdaniBenchmarkFile) {
  ReadOptions o;
  o.radius = 0.25;
  const Instance inst = read_instance(shared_path("benchmarks/behdani/tp-30-1"), o);
  EXPECT_EQ(inst.disk_count(), 30u);
  EXPECT_TRUE(inst.has_depot());
}

TEST(InstanceReader, NativeCsvPutsDepotFirst) {
  const Instance inst = read_instance(data_path("good/native.csv"));
  ASSERT_EQ(inst.size(), 3u);
  EXPECT_EQ(inst[0].role, Target::Role::kDepot);
  EXPECT_EQ(tspcn::testing::center(inst[1]).x, 10);
  EXPECT_EQ(tspcn::testing::radius(inst[2]), 2);
}

TEST(InstanceReader, NativeCsvWithZ) {
  ReadOptions o;
  o.three_d = true;
  const Instance inst = read_instance(data_path("good/native_3d.csv"), o);
  EXPECT_EQ(tspcn::testing::center(inst[1]).z, 10);
}

struct BrokenFile {
  const char* file;
  int line;  // 0: no line in the message
  const char* words;
};

class BrokenInstance : public ::testing::TestWithParam<BrokenFile> {};

TEST_P(BrokenInstance, ClearErrorNamingFileAndLine) {
  const BrokenFile& b = GetParam();
  const std::string path = data_path(std::string("broken/") + b.file);
  ReadOptions o;
  if (std::string(b.file).find("behdani") != std::string::npos) o.radius = 1.0;
  try {
    read_instance(path, o);
    FAIL() << "no error for " << b.file;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    if (b.line > 0) {
      EXPECT_NE(msg.find(path + ":" + std::to_string(b.line) + ":"), std::string::npos) << msg;
    }
    EXPECT_NE(msg.find(b.words), std::string::npos) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Defects, BrokenInstance,
    ::testing::Values(BrokenFile{"nan_radius.cetsp", 2, "not a finite number"},
                      BrokenFile{"negative_radius.cetsp", 2, "negative radius"},
                      BrokenFile{"malformed_number.cetsp", 2, "'4x'"},
                      BrokenFile{"too_few_columns.cetsp", 2, "expected 'x y z r"},
                      BrokenFile{"too_many_columns.cetsp", 1, "expected 'x y z r"},
                      BrokenFile{"infinite_radius.cetsp", 1, "not a finite number"},
                      BrokenFile{"empty.cetsp", 0, "no data lines"},
                      BrokenFile{"only_comments.cetsp", 0, "no data lines"},
                      BrokenFile{"bad_depot_comment.cetsp", 1, "'two'"},
                      BrokenFile{"behdani_depot_only.txt", 0, "no disks"},
                      BrokenFile{"behdani_short_line.txt", 3, "expected 'x y'"},
                      BrokenFile{"three_columns.txt", 1, "unknown format"},
                      BrokenFile{"csv_short_row.csv", 2, "expected 3 fields"},
                      BrokenFile{"csv_missing_radius_column.csv", 1, "x, y and r"},
                      BrokenFile{"csv_two_depots.csv", 3, "second depot"},
                      BrokenFile{"csv_unknown_column.csv", 1, "unknown CSV column"},
                      BrokenFile{"csv_depot_with_radius.csv", 2, "radius 0"}),
    [](const auto& info) {
      std::string s = info.param.file;
      for (char& c : s)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return s;
    });

TEST(InstanceReader, MissingFile) {
  EXPECT_THROW(read_instance(data_path("no_such_file.cetsp")), InputError);
}

TEST(InstanceReader, BehdaniNeedsRadius) {
  try {
    read_instance(data_path("good/behdani.txt"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--radius"), std::string::npos);
  }
}

TEST(InstanceReader, AcceptsAUtf8ByteOrderMark) {
  std::istringstream in("\xEF\xBB\xBF//Depot: 0, 0, 0\n1 2 0 0.5\n4 5 0 0.5\n");
  const Instance inst = read_instance(in, "bom.cetsp");
  EXPECT_TRUE(inst.has_depot());
  EXPECT_EQ(inst.disk_count(), 2u);
}

TEST(InstanceReader, TwoDepotCommentsAreAnErrorNamingBothLines) {
  std::istringstream in("//Depot: 0, 0, 0\n1 2 0 0.5\n//Depot is 3, 3, 0\n4 5 0 0.5\n");
  try {
    read_instance(in, "two.cetsp");
    FAIL() << "two depots read";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("two.cetsp:3"), std::string::npos) << what;
    EXPECT_NE(what.find("line 1"), std::string::npos) << what;
  }
}

// Found by tests/mutation/run: the reader skipped it, ../shared/tools/verify-solution refuses
// the file, so the tour could not be checked.
TEST(InstanceReader, AHashCommentInAMennellFileIsAnErrorNamingItsLine) {
  expect_error_at("//Depot: 0, 0, 0\n1 2 0 0.5\n# a note\n4 5 0 0.5\n", "hash.cetsp",
                  "hash.cetsp:3:");
}

TEST(InstanceReader, ACarriageReturnInsideALineIsAnErrorNamingItsLine) {
  expect_error_at("//Depot: 0, 0, 0\r\n1 2 0 0.5\r\n4 \r5 0 0.5\r\n", "cr.cetsp", "cr.cetsp:3:");
}

// Found by tests/mutation/run (seed 11): a form feed was read as a space, the checker reads it as
// a line end.
TEST(InstanceReader, AFormFeedOrVerticalTabInsideALineIsAnErrorNamingItsLine) {
  expect_error_at("1 2 0 0.5\n4 5\f0 0.5\n", "ff.cetsp", "ff.cetsp:2:");
  expect_error_at("1 2 0 0.5\n4 5 0 0.5\n7 7\v0 1\n", "vt.cetsp", "vt.cetsp:3:");
  expect_error_at("1 2 0 0.5\n4 5 \xE2\x80\xA8 0 0.5\n", "ls.cetsp", "ls.cetsp:2:");
}

TEST(InstanceReader, ACoordinateBeyond1e100IsAnErrorNamingItsLine) {  // 1e308: lengths inf
  expect_error_at("1 2 0 0.5\n1e308 5 0 0.5\n4 5 0 0.5\n", "huge.cetsp", "huge.cetsp:2:");
}

TEST(InstanceReader, ALineOfSeparatorsIsAnError) {  // found by fuzz_instance_reader (a crash)
  expect_error_at(",\n#\nr\n", "commas.cetsp", "commas.cetsp:1:");
}

TEST(InstanceReader, BadRadiusOption) {
  ReadOptions o;
  o.radius = -1.0;
  EXPECT_THROW(read_instance(data_path("good/behdani.txt"), o), InputError);
}

TEST(Instance, ValidatesItself) {
  EXPECT_THROW(Instance({}, 2), InputError);
  EXPECT_THROW(Instance({tspcn::testing::disk({0, 0, 0}, -1.0)}, 2), InputError);
  EXPECT_THROW(Instance({tspcn::testing::disk({0, 0, 0}, 1.0), Target::depot({0, 0, 0})}, 2),
               InputError);
  EXPECT_THROW(Instance({Target::depot({0, 0, 0})}, 2), InputError);  // a depot alone
  EXPECT_NO_THROW(Instance({tspcn::testing::disk({0, 0, 0}, 0.0)}, 2));
}

}  // namespace
}  // namespace tspcn
