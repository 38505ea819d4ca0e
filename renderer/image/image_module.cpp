#include "image/image_module.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "base/error.h"

namespace pathcast::image {
namespace fs = std::filesystem;

namespace {

fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

struct Loaded {
  const PcImageModule* module = nullptr;
  std::string error;
};

Loaded load() {
  const std::vector<std::string> candidates = module_candidates();
  std::string file;
  for (const std::string& c : candidates)
    if (::access(c.c_str(), F_OK) == 0) {
      file = c;
      break;
    }
  if (file.empty()) {
    std::string tried;
    for (const std::string& c : candidates) tried += (tried.empty() ? "" : " or ") + c;
    return {nullptr, "cannot load the image module " + tried + ": no such file (reading images needs it)"};
  }
  const std::string prefix = "cannot load the image module " + file + ": ";
  void* library = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* why = ::dlerror();
    return {nullptr, prefix + (why ? why : "dlopen failed")};
  }
  auto entry = reinterpret_cast<PcImageEntry>(::dlsym(library, PATHCAST_IMAGE_ENTRY));
  if (entry == nullptr) {
    const char* why = ::dlerror();
    return {nullptr, prefix + (why ? why : "no entry point " PATHCAST_IMAGE_ENTRY)};
  }
  const PcImageModule* module = entry();
  if (module == nullptr || module->abi != PATHCAST_IMAGE_ABI)
    return {nullptr, prefix + "it is of another pathcast version (interface " +
                         std::to_string(module ? module->abi : 0) + ", expected " +
                         std::to_string(PATHCAST_IMAGE_ABI) + ")"};
  return {module, {}};
}

}  // namespace

std::vector<std::string> module_candidates() {
  if (const char* env = std::getenv("PATHCAST_IMAGE_MODULE"); env != nullptr && *env != '\0') return {env};
  const fs::path dir = executable_dir();
  return {(dir / kModuleFile).string(),
          (dir / ".." / "lib" / "pathcast" / kModuleFile).lexically_normal().string()};
}

const PcImageModule& image_module() {
  static const Loaded loaded = load();
  if (loaded.module == nullptr) throw Error(ExitCode::Internal, loaded.error);
  return *loaded.module;
}

void require_image_module() { (void)image_module(); }

}  // namespace pathcast::image
