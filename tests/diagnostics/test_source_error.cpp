// The one text of a located error: every stage's messages go through it, and the
// table-driven error tests of the language, the bond graph and the scene script compare
// whole messages against it, so its exact bytes are fixed here.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "diagnostics/source_error.h"

namespace {

using bondsim::SourceError;
using bondsim::SourceLoc;

TEST(FormatLocation, LeavesOutUnknownParts) {
  EXPECT_EQ(bondsim::format_location({"m.bgm", 12, 7}), "m.bgm:12:7");
  EXPECT_EQ(bondsim::format_location({"m.bgm", 12, 0}), "m.bgm:12");
  EXPECT_EQ(bondsim::format_location({"m.bgm", 0, 0}), "m.bgm");
  // A column without a line means nothing: the file alone.
  EXPECT_EQ(bondsim::format_location({"m.bgm", 0, 7}), "m.bgm");
  EXPECT_EQ(bondsim::format_location({}), "");
}

TEST(LocationPrefix, IsEmptyWithoutAFile) {
  EXPECT_EQ(bondsim::location_prefix({"dir/m.bgm", 3, 1}), "dir/m.bgm:3:1: ");
  EXPECT_EQ(bondsim::location_prefix({"m.bgm", 0, 0}), "m.bgm: ");
  EXPECT_EQ(bondsim::location_prefix({"", 3, 1}), "");
}

TEST(FormatLineColumn, IsLineThenColumn) {
  EXPECT_EQ(bondsim::format_line_column({"s.txt", 40, 3}), "40:3");
  EXPECT_EQ(bondsim::format_line_column({"s.txt", 9, 12}), "9:12");
}

TEST(FormatError, FullLocationMessageAndNotes) {
  EXPECT_EQ(bondsim::format_error({"m.bgm", 4, 11}, "found ')', expected a name"),
            "m.bgm:4:11: error: found ')', expected a name");
  EXPECT_EQ(bondsim::format_error({"m.bgm", 4, 11}, "found a second model B, expected one",
                                  {"first model A at m.bgm:1:1", "imported at top.bgm:2:1"}),
            "m.bgm:4:11: error: found a second model B, expected one\n"
            "  note: first model A at m.bgm:1:1\n"
            "  note: imported at top.bgm:2:1");
}

TEST(FormatError, WholeFileAndNoFile) {
  EXPECT_EQ(bondsim::format_error({"m.bgm", 0, 0}, "cannot read file"), "m.bgm: error: cannot read file");
  EXPECT_EQ(bondsim::format_error({}, "singular system"), "error: singular system");
  EXPECT_EQ(bondsim::format_error({}, "singular system", {"equation 3"}),
            "error: singular system\n  note: equation 3");
}

TEST(SourceError, KeepsItsPartsAndPrintsTheFormattedText) {
  const SourceLoc at{"scene.txt", 7, 2};
  const std::vector<std::string> notes{"searched in parts/"};
  try {
    throw SourceError(at, "found no part 'base.stl', expected a readable STL file", notes);
  } catch (const std::runtime_error& e) {
    // Callers that know only std::runtime_error still print the whole text.
    EXPECT_STREQ(e.what(), "scene.txt:7:2: error: found no part 'base.stl', expected a readable STL file\n"
                           "  note: searched in parts/");
    const auto* s = dynamic_cast<const SourceError*>(&e);
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(s->where().file, "scene.txt");
    EXPECT_EQ(s->where().line, 7);
    EXPECT_EQ(s->where().column, 2);
    EXPECT_EQ(s->message(), "found no part 'base.stl', expected a readable STL file");
    EXPECT_EQ(s->notes(), notes);
  }
}

}  // namespace
