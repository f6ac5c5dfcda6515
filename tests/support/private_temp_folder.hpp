#pragma once
// A folder of the test's own for the files it writes: made by mkdtemp under the system's temporary folder
// ($TMPDIR, else /tmp) with a name no other process can have, removed with everything in it when the object
// goes. A fixed name in the temporary folder is shared by every test that ctest runs beside it (ctest -j) and
// by another checkout's tests on the same machine: one rewrites the file while the other reads it.
//
//   const PrivateTempFolder& folder = private_temp_folder();   // one per test process, removed at exit
//   const std::string clip = folder.file("clip.csv");
#include <stdlib.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace ergopop::test_support {

class PrivateTempFolder {
 public:
  PrivateTempFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "ergopop_test_XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("cannot make a private temporary folder from " + pattern);
    path_ = pattern;
  }
  ~PrivateTempFolder() {
    std::error_code ignored;  // a destructor must not throw; a leftover folder is only litter
    std::filesystem::remove_all(path_, ignored);
  }
  PrivateTempFolder(const PrivateTempFolder&) = delete;
  PrivateTempFolder& operator=(const PrivateTempFolder&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  // The path of `name` inside the folder (nothing is created).
  [[nodiscard]] std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// The test process's folder, made on first use and removed when the process exits normally (ctest runs each
// discovered test in a process of its own, so two tests never share it).
inline const PrivateTempFolder& private_temp_folder() {
  static const PrivateTempFolder folder;
  return folder;
}

}  // namespace ergopop::test_support
