// Helpers shared by the libFuzzer targets of fuzz/ (see fuzz/CMakeLists.txt and
// scripts/fuzz.sh): the readers take file names, so each input is written to a file
// of this process (in /dev/shm when it exists: no disk traffic) before it is read.

#ifndef APR_FUZZ_COMMON_H
#define APR_FUZZ_COMMON_H

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <unistd.h>

namespace apr_fuzz {

// A file name of this process with the extension `ext` (".off", ...).
inline std::string scratch_path(const std::string& ext)
{
  static const std::string folder = std::filesystem::is_directory("/dev/shm") ? "/dev/shm"
                                      : std::filesystem::temp_directory_path().string();
  return folder + "/apr_fuzz_" + std::to_string(::getpid()) + ext;
}

// Writes `size` bytes to `path` (replacing it).
inline void write_file(const std::string& path, const std::uint8_t* data, std::size_t size)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if(!out)
  {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
}

// A finding that is not a crash: prints it and aborts, so that libFuzzer keeps the input.
[[noreturn]] inline void fail(const std::string& what)
{
  std::fprintf(stderr, "fuzz: invariant broken: %s\n", what.c_str());
  std::abort();
}

// The programs' messages (std::cout, std::cerr) are not wanted at millions of runs a
// minute; libFuzzer's own output does not go through them.
inline void silence_streams()
{
  std::cout.rdbuf(nullptr);
  std::cerr.rdbuf(nullptr);
}

} // namespace apr_fuzz

#endif // APR_FUZZ_COMMON_H
