// Atomic writes: a reader sees the old file or the whole new one, and an abandoned write
// leaves nothing behind.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/atomic_writer.h"
#include "tests/core/format_test_util.h"

namespace colorscan::core {
namespace {

using testing::ScratchDir;

class AtomicWrites : public ScratchDir {
 protected:
  std::vector<std::string> Files() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    return names;
  }
};

const std::string kNew(3 << 20, 'n');  // larger than the writer's buffer: it reaches the disk early

TEST_F(AtomicWrites, TheOldFileStaysWholeUntilCommit) {
  WriteFileAtomically(Path("f"), "old");
  AtomicFileWriter writer(Path("f"));
  writer.Write(kNew);
  EXPECT_EQ(ReadWholeFile(Path("f")), "old");
  writer.Commit();
  EXPECT_EQ(ReadWholeFile(Path("f")), kNew);
  EXPECT_EQ(Files(), std::vector<std::string>{"f"});  // no temporary file left
}

TEST_F(AtomicWrites, AnAbandonedWriteLeavesNothing) {
  {
    AtomicFileWriter writer(Path("f"));
    writer.Write(kNew);
  }
  EXPECT_TRUE(Files().empty());
}

TEST_F(AtomicWrites, AWriterKilledMidWriteLeavesTheOldFileIntact) {
  WriteFileAtomically(Path("f"), "old");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    AtomicFileWriter writer(Path("f"));
    writer.Write(kNew);  // flushed to the temporary file
    ::raise(SIGKILL);    // no destructor, no commit: as a power cut would leave it
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(ReadWholeFile(Path("f")), "old");
  // The torn temporary file is beside it under a name no reader takes for the target.
  const auto files = Files();
  ASSERT_EQ(files.size(), 2u);
  for (const auto& name : files) {
    if (name == "f") continue;
    EXPECT_EQ(name.rfind("f.partial-", 0), 0u) << name;
  }
}

TEST_F(AtomicWrites, AnUnwritableTargetIsARuntimeErrorNamingIt) {
  try {
    AtomicFileWriter writer(Path("no/such/folder/f"));
    FAIL() << "no error";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/folder/f"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace colorscan::core
