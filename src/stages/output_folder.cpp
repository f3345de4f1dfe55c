// output_folder.cpp — temporary sibling folder, then rename.
#include "interlock/output_folder.h"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace interlock {
namespace fs = std::filesystem;

namespace {

fs::path clean(const std::string& dir) {
  fs::path p = fs::path(dir).lexically_normal();
  if (!p.empty() && p.filename().empty()) p = p.parent_path();  // "out/" -> "out"
  return p;
}

/// SIGINT, SIGTERM, SIGHUP and SIGQUIT held while it lives (in this thread, the only one
/// running while the folder is written): a Ctrl-C then takes effect once the folder is in
/// place or cleaned up, never between the temporary folder's first file and its rename.
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t held;
    sigemptyset(&held);
    for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&held, s);
    active_ = pthread_sigmask(SIG_BLOCK, &held, &before_) == 0;
  }
  ~SignalsHeld() {
    if (active_) pthread_sigmask(SIG_SETMASK, &before_, nullptr);
  }
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;

 private:
  sigset_t before_{};
  bool active_ = false;
};

}  // namespace

Status check_output_folder(const std::string& dir, const bool force) {
  const fs::path p = clean(dir);
  std::error_code ec;
  if (p.empty()) return make_error(ErrorCode::InvalidArgument, "-o needs a folder name");
  if (fs::exists(p, ec) && !force)
    return make_error(ErrorCode::InvalidArgument,
                      p.string() + " already exists; use --force to replace it (only after a successful run)");
  if (fs::exists(p, ec) && !fs::is_directory(p, ec))
    return make_error(ErrorCode::OutputFailure, p.string() + " exists and is not a folder");
  // Missing parents are made when the folder is written (like mkdir -p); the nearest one
  // that exists must be a folder.
  fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
  while (!fs::exists(parent, ec) && parent.has_parent_path() && parent != parent.parent_path()) parent = parent.parent_path();
  if (fs::exists(parent, ec) && !fs::is_directory(parent, ec))
    return make_error(ErrorCode::OutputFailure, "cannot write " + p.string() + ": " + parent.string() + " is not a folder");
  return Ok{};
}

Status write_output_folder(const std::string& dir, const std::vector<OutputFile>& files, const bool force) {
  if (Status st = check_output_folder(dir, force); !st) return st;
  const fs::path target = clean(dir);
  const std::string suffix = ".interlock-tmp-" + std::to_string(::getpid());
  const fs::path tmp = target.string() + suffix;
  const SignalsHeld held;  // released on every return below, after the cleanup
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  fs::remove_all(tmp, ec);
  auto fail = [&](const std::string& what) {
    std::error_code ignored;
    fs::remove_all(tmp, ignored);
    return make_error(ErrorCode::OutputFailure, "cannot write " + target.string() + ": " + what);
  };
  if (!fs::create_directory(tmp, ec)) return fail("cannot create " + tmp.string() + (ec ? ": " + ec.message() : ""));
  for (const OutputFile& f : files) {
    const fs::path path = tmp / f.name;
    if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(f.bytes.data(), std::streamsize(f.bytes.size()));
    out.close();
    if (!out) return fail("writing " + f.name + " failed (disk full?)");
  }
  if (fs::exists(target, ec)) {
    const fs::path old = target.string() + ".interlock-old-" + std::to_string(::getpid());
    fs::remove_all(old, ec);
    fs::rename(target, old, ec);
    if (ec) return fail("cannot move the old folder aside: " + ec.message());
    fs::rename(tmp, target, ec);
    if (ec) {
      std::error_code ignored;
      fs::rename(old, target, ignored);
      return fail("cannot rename the new folder into place: " + ec.message());
    }
    fs::remove_all(old, ec);
    return Ok{};
  }
  fs::rename(tmp, target, ec);
  if (ec) return fail("cannot rename the new folder into place: " + ec.message());
  return Ok{};
}

}  // namespace interlock
