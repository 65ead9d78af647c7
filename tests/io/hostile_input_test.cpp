// Hostile and careless scenario input (issue 17): self-referencing aliases, alias bombs, deep
// nesting, files that are not regular or too large, UTF-16, and messages that must stay bounded
// and escaped. Each must be an InputError with its own message, never a crash or a hang.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "core/error.h"
#include "io/file_name.h"
#include "io/input_file.h"
#include "io/scenario_yaml.h"
#include "tests/io/scratch_dir.h"

namespace gs {
namespace {

std::string load_error(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  try {
    load_scenario_text(yaml, "hostile.yaml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string file_error(const std::string& path) {
  try {
    load_scenario(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

void write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(HostileInput, SelfReferencingAliasesAreRefused) {
  const std::string cycle = "an alias refers to a node that contains it";
  EXPECT_HAS(load_error("body: &s [*s]\n"), "hostile.yaml:1:");
  EXPECT_HAS(load_error("body: &s [*s]\n"), cycle);
  EXPECT_HAS(load_error("physics: &p\n  <<: *p\n"), cycle);
  EXPECT_HAS(load_error("body: &m {a: *m}\n"), cycle);
  EXPECT_HAS(load_error("", {"body=&a [*a]"}), "--set body=&a [*a]: " + cycle);
}

TEST(HostileInput, AnAliasToASiblingStillWorks) {
  EXPECT_NO_THROW(load_scenario_text(
      "camera:\n  keyframes:\n    - {t: 0, position: &p [0, -0.1, 0.02], target: [0, 0, 0]}\n"
      "light:\n  keyframes:\n    - {t: 0, position: *p}\n",
      "alias.yaml"));
}

// "Billion laughs": nine levels of nine aliases each would expand to 9^9 nodes.
TEST(HostileInput, AliasExpansionIsCapped) {
  std::string yaml = "x0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int level = 1; level <= 9; ++level) {
    const std::string prev = "*a" + std::to_string(level - 1);
    yaml += "x" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
    for (int i = 0; i < 9; ++i) yaml += (i ? ", " : "") + prev;
    yaml += "]\n";
  }
  const auto start = std::chrono::steady_clock::now();
  const std::string error = load_error(yaml);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_HAS(error, "aliases expand this YAML to more than");
  EXPECT_LT(seconds, 10.0) << "the cap must stop the expansion early";
}

TEST(HostileInput, NestingIsCappedWithItsOwnMessage) {
  const std::string message = "nest deeper than 64 levels";
  // Deeper than our cap, and deeper than yaml-cpp's own guard (which says only "bad file").
  for (int depth : {65, 100, 600, 5000}) {
    const std::string yaml = "body: " + std::string(depth, '[') + std::string(depth, ']') + "\n";
    const std::string error = load_error(yaml);
    EXPECT_HAS(error, message);
    EXPECT_EQ(error.find("bad file"), std::string::npos) << error;
  }
  std::string path = "a";
  for (int i = 0; i < 200; ++i) path += ".a";
  EXPECT_HAS(load_error("", {path + "=1"}), "has more than 64 parts");
}

TEST(HostileInput, OnlyRegularFilesOfBoundedSizeAreRead) {
  const Scratch dir("hostile-files");
  EXPECT_HAS(file_error(dir / ""), "it is a directory");
  EXPECT_HAS(file_error("/dev/zero"), "/dev/zero: cannot read scenario file: it is a character");
  const std::string fifo = (dir / "fifo.yaml").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_HAS(file_error(fifo), "it is a FIFO");  // and returns: nothing writes to it
  const std::string big = (dir / "big.yaml").string();
  write(big, "# " + std::string(kMaxScenarioBytes, 'x') + "\n");
  EXPECT_HAS(file_error(big), "allowed: a regular file of at most 1 MiB");
  for (const std::string& base : {std::string("subdir"), std::string("/dev/zero"),
                                  std::string("fifo.yaml"), std::string("big.yaml")}) {
    std::filesystem::create_directories(dir / "subdir");
    const std::string scene = (dir / "scene.yaml").string();
    write(scene, "base: " + base + "\n");
    const std::string error = file_error(scene);
    EXPECT_HAS(error, scene + ":1:7: base: cannot read");
    EXPECT_HAS(error, "(allowed: a regular file");
  }
}

TEST(HostileInput, Utf16IsNamed) {
  const Scratch dir("hostile-utf16");
  const std::string bom = (dir / "bom.yaml").string();
  write(bom, std::string("\xFF\xFE"
                         "b\0o\0d\0y\0:\0",
                         12));
  EXPECT_HAS(file_error(bom), "it is UTF-16 (little-endian byte-order mark)");
  const std::string bare = (dir / "bare.yaml").string();
  write(bare, std::string("b\0o\0d\0y\0:\0", 10));
  EXPECT_HAS(file_error(bare), "UTF-16 or UTF-32 without a byte-order mark");
}

TEST(HostileInput, MessagesQuoteABoundedEscapedExcerpt) {
  const Scratch dir("hostile-excerpt");
  std::string lines;
  for (int i = 0; i < 200; ++i)
    lines += "user" + std::to_string(i) + ":x:1000:1000::/home:/bin/sh\n";
  write(dir / "passwd", lines);
  write(dir / "scene.yaml", "base: passwd\n");
  const std::string base_error = file_error((dir / "scene.yaml").string());
  EXPECT_HAS(base_error, "expected a map of scenario keys");
  EXPECT_EQ(base_error.find("user3:"), std::string::npos) << "a whole file echoed";
  EXPECT_LT(base_error.size(), 600u) << base_error;

  const std::string huge_key(5'000'000, 'k');
  const std::string key_error = load_error("", {huge_key + "=1"});
  EXPECT_HAS(key_error, "unknown key 'kkkk");
  EXPECT_LT(key_error.size(), 1000u);

  const std::string cr_error = load_error("bo\rdy: 1\n");
  EXPECT_HAS(cr_error, "bo\\rdy");
  EXPECT_EQ(cr_error.find('\r'), std::string::npos) << "control characters must be escaped";
  EXPECT_EQ(excerpt("a\x1b[2Jb"), "a\\x1B[2Jb");
  EXPECT_EQ(excerpt(std::string(100, 'z'), 10), "zzzzzzzzzz... (100 bytes)");
}

TEST(HostileInput, NamesThatWouldLeaveTheOutputDirectoryAreRefused) {
  for (const char* name : {"../../escaped", "/tmp/absolute", "", ".hidden", "a/b", "a\\b", "x\\ty"})
    EXPECT_HAS(load_error("", {std::string("name=\"") + name + "\""}), "name: ") << name;
  EXPECT_HAS(load_error("", {"name=\"../../escaped\""}), "contains a path separator");
  EXPECT_HAS(load_error("", {"name=\"\""}), "the name is empty");
  EXPECT_HAS(load_error("", {"name=.hidden"}), "starts with '.'");
  EXPECT_HAS(load_error("", {"name=" + std::string(kMaxFileNameStem + 1, 'n')}), "101 bytes");
  EXPECT_EQ(file_name_problem("necked-pull_2"), "");
  EXPECT_THROW(output_file_name("..", ".h5"), InputError);
  EXPECT_EQ(output_file_name("run", ".h5"), "run.h5");
}

TEST(HostileInput, OutputsDirectoryStaysBelowTheWorkingDirectory) {
  EXPECT_HAS(load_error("outputs: {directory: /etc}\n"),
             "hostile.yaml:1:22: outputs.directory: '/etc' is an absolute path");
  EXPECT_HAS(load_error("", {"outputs.directory=out/../../up"}), "has a '..' part");
  EXPECT_EQ(output_directory_problem("out/run-1"), "");
}

TEST(HostileInput, CameraOverflowIsBlamedOnThePosition) {
  const std::string error = load_error(
      "camera:\n  keyframes:\n    - {t: 0, position: [1e308, 1e308, 0], target: [-1e308, 0, 0]}\n");
  EXPECT_HAS(error, "camera.keyframes.0.position: so far from the target");
  EXPECT_EQ(error.find("camera.up"), std::string::npos) << error;
}

}  // namespace
}  // namespace gs
