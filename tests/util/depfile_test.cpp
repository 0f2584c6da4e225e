#include "util/depfile.h"

#include <gtest/gtest.h>

#include "error_of.h"
#include "test_dir.h"
#include "util/atomic_file.h"

namespace cf {
namespace {

TEST(Depfile, EscapesWhatMakeWouldSplitOrExpand) {
  EXPECT_EQ(make_escaped("plain/name_1.exr"), "plain/name_1.exr");
  EXPECT_EQ(make_escaped("my scans/a b.exr"), "my\\ scans/a\\ b.exr");
  EXPECT_EQ(make_escaped("tab\there"), "tab\\\there");
  EXPECT_EQ(make_escaped("c:d#e"), "c\\:d\\#e");
  EXPECT_EQ(make_escaped("cost$5"), "cost$$5");
  // A backslash is literal unless it precedes a special character; there it
  // is doubled so that it does not escape it.
  EXPECT_EQ(make_escaped("a\\b"), "a\\b");
  EXPECT_EQ(make_escaped("a\\ b"), "a\\\\\\ b");
  EXPECT_EQ(make_escaped("a%b"), "a%b");
}

TEST(Depfile, ALineBreakCannotBeWritten) {
  EXPECT_NE(test::error_message([] { make_escaped("a\nb"); }).find("line break"), std::string::npos);
}

TEST(Depfile, RuleListsEachPrerequisiteOnce) {
  EXPECT_EQ(make_rule({"f.exr", "f.png"}, {"scene.json", "step 1.obj", "scene.json", "t.exr"}),
            "f.exr f.png: \\\n  scene.json \\\n  step\\ 1.obj \\\n  t.exr\n"
            "\nscene.json:\n\nstep\\ 1.obj:\n\nt.exr:\n");
  EXPECT_EQ(make_rule({"f.exr"}, {}), "f.exr:\n");
}

TEST(Depfile, IsWrittenWhole) {
  const auto path = test::test_path("frame.d");
  write_depfile(path, {"frame.exr"}, {"scene.json"});
  EXPECT_EQ(read_file(path), "frame.exr: \\\n  scene.json\n\nscene.json:\n");
}

}  // namespace
}  // namespace cf
