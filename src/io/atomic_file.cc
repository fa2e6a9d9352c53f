#include "io/atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "io/input_error.h"

namespace stratosat {

AtomicFile::AtomicFile(const std::string& path) : path_(path) {
  const std::filesystem::path p(path);
  tmp_ = (p.parent_path() / ("." + p.filename().string() + ".tmp." + std::to_string(getpid())))
             .string();
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_)
    throw InputError(path, "", "cannot write output file (folder missing or not writable)");
  out_.precision(17);
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(tmp_.c_str());
  }
}

void AtomicFile::Commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    std::remove(tmp_.c_str());
    throw InputError(path_, "", "could not write the output file completely (disk full?)");
  }
  committed_ = true;
}

void EnsureDirectory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw InputError(dir, "", "cannot create output folder: " + ec.message());
  }
}

}  // namespace stratosat
