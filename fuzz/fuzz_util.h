#pragma once
// Shared by the harnesses: write the input to a per-process temp file for the
// loaders that read files.
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

inline std::string WriteFuzzInput(const uint8_t* data, size_t size, const char* ext) {
  const std::string path = "/tmp/autograsp_fuzz_" + std::to_string(getpid()) + ext;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}
