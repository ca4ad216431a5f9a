// Imports and model paths: the search order (importing folder, models/lib above the
// model, --lib folders, $BONDSIM_LIB), each file loaded once, MODEL resolution
// (path, path.bgm, path/basename.bgm), and the errors with their locations.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "diagnostics/source_error.h"
#include "bondsim/lang/program.h"

namespace {

namespace fs = std::filesystem;
using bondsim::SourceError;
using bondsim::lang::load_program;
using bondsim::lang::resolve_model_path;

class Imports : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("bondsim_imports_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
    ::unsetenv("BONDSIM_LIB");
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path write(const fs::path& rel, const std::string& text) {
    const fs::path p = root_ / rel;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }
  fs::path root_;
};

TEST_F(Imports, FromTheImportingFolderAndTransitively) {
  write("m/a.bgm", "import b;\ncomponent A { port p; }\n");
  write("m/b.bgm", "import a;  // a cycle of imports is fine: each file loads once\ncomponent B { port p; }\n");
  const auto model = write("m/top.bgm", "import a;\nimport \"b.bgm\";\nmodel top { }\n");
  const auto prog = load_program(model, {});
  EXPECT_EQ(prog.files.size(), 3u);
  EXPECT_EQ(prog.components.count("A"), 1u);
  EXPECT_EQ(prog.components.count("B"), 1u);
  ASSERT_NE(prog.model, nullptr);
  EXPECT_EQ(prog.model->name, "top");
}

TEST_F(Imports, ModelsLibFoundByWalkingUp) {
  write("proj/models/lib/mech.bgm", "component Mass { port p; }\n");
  const auto model = write("proj/models/robot/robot.bgm", "import mech;\nmodel robot { }\n");
  const auto prog = load_program(model, {});
  EXPECT_EQ(prog.components.count("Mass"), 1u);
  // Also from a test folder elsewhere in the project.
  const auto other = write("proj/tests/engine/models/x.bgm", "import mech;\nmodel x { }\n");
  EXPECT_EQ(load_program(other, {}).components.count("Mass"), 1u);
}

TEST_F(Imports, LibOptionAndEnvironment) {
  write("libA/one.bgm", "component One { }\n");
  write("libB/two.bgm", "component Two { }\n");
  const auto model = write("m/m.bgm", "import one;\nimport two;\nmodel m { }\n");
  ::setenv("BONDSIM_LIB", (root_ / "nowhere").string().append(":").append((root_ / "libB").string()).c_str(), 1);
  const auto prog = load_program(model, {root_ / "libA"});
  EXPECT_EQ(prog.components.count("One"), 1u);
  EXPECT_EQ(prog.components.count("Two"), 1u);
  ::unsetenv("BONDSIM_LIB");
}

TEST_F(Imports, NotFoundListsTheFoldersSearched) {
  const auto model = write("m/m.bgm", "model m { }\n\n  import nothere;\n");
  try {
    load_program(model, {root_ / "extra"});
    FAIL();
  } catch (const SourceError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().column, 3);
    const std::string w = e.what();
    EXPECT_NE(w.find("found no file nothere.bgm for import 'nothere'"), std::string::npos) << w;
    EXPECT_NE(w.find("note: searched " + (root_ / "m").string()), std::string::npos) << w;
    EXPECT_NE(w.find("note: searched " + (root_ / "extra").string()), std::string::npos) << w;
  }
}

TEST_F(Imports, DuplicateComponentAndModelInLibrary) {
  write("m/a.bgm", "component Same { }\n");
  auto model = write("m/m.bgm", "import a;\ncomponent Same { }\nmodel m { }\n");
  try {
    load_program(model, {});
    FAIL();
  } catch (const SourceError& e) {
    EXPECT_NE(std::string(e.what()).find("second definition of component Same"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("first defined at"), std::string::npos) << e.what();
  }
  write("m/withmodel.bgm", "model other { }\n");
  model = write("m/m2.bgm", "import withmodel;\nmodel m { }\n");
  try {
    load_program(model, {});
    FAIL();
  } catch (const SourceError& e) {
    EXPECT_EQ(e.where().line, 1);
    EXPECT_EQ(e.where().column, 7);
    EXPECT_NE(std::string(e.what()).find("in an imported library file"), std::string::npos) << e.what();
  }
}

TEST_F(Imports, ModelFileWithoutModel) {
  const auto model = write("m/lib_only.bgm", "component A { }\n");
  EXPECT_THROW(load_program(model, {}), SourceError);
}

TEST_F(Imports, ModelPathResolution) {
  const auto direct = write("models/pend.bgm", "model pend { }\n");
  const auto inside = write("models/abb_irb1600/abb_irb1600.bgm", "model abb { }\n");
  EXPECT_EQ(resolve_model_path(direct), direct);
  EXPECT_EQ(resolve_model_path(root_ / "models/pend"), direct);
  EXPECT_EQ(resolve_model_path(root_ / "models/abb_irb1600"), inside);
  EXPECT_EQ(resolve_model_path(root_ / "models/abb_irb1600/"), root_ / "models/abb_irb1600/abb_irb1600.bgm");
  try {
    resolve_model_path(root_ / "models/none");
    FAIL();
  } catch (const SourceError& e) {
    EXPECT_NE(std::string(e.what()).find("note: tried " + (root_ / "models/none.bgm").string()), std::string::npos);
  }
}

}  // namespace
