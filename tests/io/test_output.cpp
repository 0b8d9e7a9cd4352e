// The atomic writer (io/output.hpp) of verify.json, results.jsonl, summary.json, sweep.yaml and
// the failing cases: it never writes through a link planted beside or at the output, and a
// directory at the output's name is bad input, with nothing left behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "platoon/core/error.hpp"
#include "platoon/io/output.hpp"

namespace fs = std::filesystem;
using platoon::io::read_file;
using platoon::io::write_file_atomic;

namespace {

fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("platoon_output_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The temporaries the writer may have left (none may remain).
int leftovers(const fs::path& dir, const std::string& stem) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind(stem + ".tmp-", 0) == 0) ++n;
  return n;
}

}  // namespace

// The old writer opened the predictable FILE.tmp-<pid> and followed a link there: a planted
// link made it overwrite the link's target and leave the output itself a link. Now the
// temporary is created exclusively under an unpredictable name, and a link at the output's
// own name is replaced by the file, not followed.
TEST(AtomicWrite, NeverWritesThroughAPlantedLink) {
  const fs::path d = fresh("links");
  std::string secret = "not yours\n";
  write_file_atomic(d / "target", secret);
  write_file_atomic(d / "target2", secret);
  fs::create_symlink(d / "target", d / ("v.json.tmp-" + std::to_string(::getpid())));
  fs::create_symlink(d / "target2", d / "v.json");
  write_file_atomic(d / "v.json", "{}\n");
  EXPECT_EQ(read_file(d / "target"), secret);
  EXPECT_EQ(read_file(d / "target2"), secret);
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(d / "v.json")));
  EXPECT_EQ(read_file(d / "v.json"), "{}\n");
  EXPECT_EQ(leftovers(d, "v.json"), 1);  // the planted link, untouched
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(d / ("v.json.tmp-" + std::to_string(::getpid())))));
}

// `verify --json DIR` or a results.jsonl that is a directory: exit 2 naming the option (an
// InputError), no temporary left; before, "cannot rename: Is a directory" (exit 1) and a
// leftover FILE.tmp-<pid>.
TEST(AtomicWrite, ADirectoryAtTheNameIsBadInputAndLeavesNothing) {
  const fs::path d = fresh("dir");
  fs::create_directories(d / "v.json");
  try {
    write_file_atomic(d / "v.json", "{}\n", "--json");
    ADD_FAILURE() << "a directory was accepted as the output";
  } catch (const platoon::core::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--json", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
  EXPECT_EQ(leftovers(d, "v.json"), 0);
  EXPECT_TRUE(fs::is_empty(d / "v.json"));
}
