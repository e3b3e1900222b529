// Outputs are written atomically, through a symbolic link to a regular file, and never over anything else.
#include <catch2/catch.hpp>

#include <sys/resource.h>

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>

#include "cfq/core/atomic_file.hpp"
#include "cfq/core/io_error.hpp"
#include "support/temp_dir.hpp"

namespace {

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("an atomic write replaces a regular file and leaves no temporary file", "[core][io]") {
  cfq::test::TempDir dir;
  const auto file = dir.write("out.txt", "old");
  cfq::core::write_file_atomically(file, "new");
  CHECK(read(file) == "new");
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path())) ++entries;
  CHECK(entries == 1);
}

TEST_CASE("an atomic write goes through a symbolic link and keeps the link", "[core][io]") {
  cfq::test::TempDir dir;
  const auto real = dir.write("real.txt", "old");
  const auto link = dir.path() / "link.txt";
  std::filesystem::create_symlink(real, link);
  cfq::core::write_file_atomically(link, "new");
  CHECK(std::filesystem::is_symlink(link));
  CHECK(read(real) == "new");
}

TEST_CASE("an atomic write refuses a target that exists and is not a regular file", "[core][io]") {
  cfq::test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "folder");
  CHECK_THROWS_AS(cfq::core::write_file_atomically(dir.path() / "folder", "x"), cfq::core::IoError);
  CHECK(std::filesystem::is_directory(dir.path() / "folder"));
  if (std::filesystem::exists("/dev/null")) {
    CHECK_THROWS_WITH(cfq::core::write_file_atomically("/dev/null", "x"),
                      Catch::Contains("it exists and is not a regular file"));
    CHECK(std::filesystem::is_character_file("/dev/null"));
  }
}

TEST_CASE("I/O errors name the path and the errno", "[core][io]") {
  const cfq::core::IoError full = cfq::core::io_error("write", "out/x.csv", ENOSPC);
  CHECK(std::string(full.what()) == "cannot write 'out/x.csv': No space left on device (ENOSPC)");
}

// A failed write is reported with its own errno however early it happened, not as "unknown error" when the
// file is committed. A file-size limit stands in for a full disk here (EFBIG where a disk gives ENOSPC: the
// same path through the code); SIGXFSZ is ignored so that the write fails instead of ending the process.
TEST_CASE("an atomic write that fails part way reports the errno of the failure", "[core][io]") {
  cfq::test::TempDir dir;
  const auto file = dir.path() / "big.txt";
  rlimit saved{};
  REQUIRE(::getrlimit(RLIMIT_FSIZE, &saved) == 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit limited = saved;
  limited.rlim_cur = 100'000;
  REQUIRE(::setrlimit(RLIMIT_FSIZE, &limited) == 0);
  std::string message;
  try {
    cfq::core::AtomicFile out(file);
    for (int line = 0; line < 100'000; ++line) out.stream() << "line " << line << " of a file too large\n";
    out.commit();
  } catch (const cfq::core::IoError& e) {
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous);
  CHECK_THAT(message, Catch::Contains("cannot write '" + file.string() + "': File too large"));
  CHECK_FALSE(std::filesystem::exists(file));
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path())) ++entries;
  CHECK(entries == 0);
}
