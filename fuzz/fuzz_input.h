// The harnesses' way of reading typed values from libFuzzer's bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include <unistd.h>

namespace reliability_fusion_fuzz
{

/// Reads the next T from the input (zero bytes once it is used up) and advances past it.
template <class T>
T take(const uint8_t*& data, std::size_t& size)
{
  T v{};
  const std::size_t n = size < sizeof(T) ? size : sizeof(T);
  std::memcpy(&v, data, n);
  data += n;
  size -= n;
  return v;
}

/// The scratch file of a harness whose reader takes a path: TMPDIR/rf_fuzz_NAME_PID.EXT (one per
/// process, so parallel runs do not meet), rewritten for every input, removed at exit.
class ScratchFile
{
public:
  ScratchFile(const std::string& name, const std::string& extension)
  {
    const char* tmp = std::getenv("TMPDIR");
    path_ = std::string(tmp ? tmp : "/tmp") + "/rf_fuzz_" + name + "_" + std::to_string(::getpid()) + extension;
  }
  ~ScratchFile() { std::remove(path_.c_str()); }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  /// The file's contents become the input's bytes.
  void write(const uint8_t* data, std::size_t size) const
  {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  const std::string& path() const { return path_; }

private:
  std::string path_;
};

}  // namespace reliability_fusion_fuzz
