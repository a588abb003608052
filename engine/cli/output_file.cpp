#include "engine/cli/output_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace ubd::cli {
namespace {

// Temporary files not yet committed, for the signal handler (async-signal-safe: fixed slots).
constexpr int kSlots = 64;
constexpr std::size_t kPathMax = 4096;
char g_temp_paths[kSlots][kPathMax];
volatile sig_atomic_t g_temp_used[kSlots];
volatile sig_atomic_t g_signal = 0;

int remember(const std::string& path) {
  if (path.size() >= kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    if (g_temp_used[i]) continue;
    std::memcpy(g_temp_paths[i], path.c_str(), path.size() + 1);
    g_temp_used[i] = 1;
    return i;
  }
  return -1;
}

void forget(const std::string& path) {
  for (int i = 0; i < kSlots; ++i)
    if (g_temp_used[i] && path == g_temp_paths[i]) g_temp_used[i] = 0;
}

void on_signal(int sig) {
  if (g_signal != 0) {  // second signal: remove what is unfinished and go
    for (int i = 0; i < kSlots; ++i)
      if (g_temp_used[i]) unlink(g_temp_paths[i]);
    _exit(128 + sig);
  }
  g_signal = sig;
}

std::string errno_text() { return std::strerror(errno); }

// Creates ".NAME.ubd-XXXXXX.EXT" (EXT kept so that encoders choosing the format by name can write
// it) in `dir` ("" or ending in '/'), mode 0644, remembered for the signal handler; its path in
// *path. The descriptor, or -1 with errno set.
int create_temp_file(const std::string& dir, const std::string& name, std::string* path) {
  const std::size_t dot = name.find_last_of('.');
  const std::string ext = dot == std::string::npos || dot == 0 ? "" : name.substr(dot);
  std::string pattern = dir + "." + name + ".ubd-XXXXXX" + ext;
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  const int fd = mkstemps(buf.data(), static_cast<int>(ext.size()));
  if (fd < 0) return -1;
  fchmod(fd, 0644);
  *path = buf.data();
  remember(*path);
  return fd;
}

// Whether `path` reaches an open descriptor: /dev/stdout, /dev/fd/N, /proc/self/fd/N or a link
// to one. Its folder is /proc's, where no temporary file can be made, and renaming over it would
// replace the link (/dev/stdout itself, as root) instead of writing to the descriptor.
bool names_a_descriptor(const std::string& path) {
  std::string at = path;
  for (int hop = 0; hop < 8; ++hop) {  // a chain of links, as far as the kernel follows one
    char dir[PATH_MAX];
    if (realpath(parent_of(at).c_str(), dir) != nullptr && std::strncmp(dir, "/proc/", 6) == 0) return true;
    struct stat st {};
    if (lstat(at.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return false;
    char target[PATH_MAX];
    const ssize_t n = readlink(at.c_str(), target, sizeof target - 1);
    if (n <= 0) return false;
    target[n] = '\0';
    at = target[0] == '/' ? std::string(target) : parent_of(at) + "/" + target;
  }
  return false;
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocking read returns, the loop sees the flag
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGHUP, &sa, nullptr);
  // A reader that went away (SIGPIPE) or a file-size limit reached (SIGXFSZ) would kill the run
  // silently, leaving temporary files; ignored, the write fails with EPIPE / EFBIG and is reported.
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGPIPE, &ignore, nullptr);
  sigaction(SIGXFSZ, &ignore, nullptr);
}

bool can_create_files_in(const std::string& dir, std::string* error) {
  std::string probe;
  const int fd = create_temp_file(dir + (dir.empty() || dir.back() == '/' ? "" : "/"), "probe", &probe);
  if (fd < 0) {
    *error = "cannot create files in " + dir + ": " + errno_text();
    return false;
  }
  close(fd);
  unlink(probe.c_str());
  forget(probe);
  return true;
}

bool interrupted() { return g_signal != 0; }
int interrupt_signal() { return g_signal; }

std::string parent_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  return stat(a.c_str(), &sa) == 0 && stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

DestinationKind destination_kind(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) return DestinationKind::kAbsent;
  if (S_ISREG(st.st_mode)) return DestinationKind::kRegular;
  if (S_ISDIR(st.st_mode)) return DestinationKind::kDirectory;
  if (S_ISFIFO(st.st_mode)) return DestinationKind::kPipe;
  if (S_ISSOCK(st.st_mode)) return DestinationKind::kSocket;
  return DestinationKind::kDevice;
}

const char* kind_name(DestinationKind kind) {
  switch (kind) {
    case DestinationKind::kAbsent: return "missing file";
    case DestinationKind::kRegular: return "regular file";
    case DestinationKind::kDirectory: return "directory";
    case DestinationKind::kPipe: return "named pipe";
    case DestinationKind::kSocket: return "socket";
    case DestinationKind::kDevice: return "device";
  }
  return "file";
}

OutputFile::~OutputFile() { abandon(); }

bool OutputFile::open(const std::string& destination, std::string* error) {
  abandon();
  destination_ = destination;
  failed_ = false;
  const DestinationKind kind = destination_kind(destination);
  if (kind == DestinationKind::kDirectory) {
    *error = destination + " is a directory";
    return false;
  }
  if (kind != DestinationKind::kAbsent && (kind != DestinationKind::kRegular || names_a_descriptor(destination))) {
    direct_ = true;  // a device, a pipe or a descriptor: no rename possible, write it directly
    // No O_CREAT: a destination that disappeared since the stat() is not created here unguarded.
    // A regular file behind a descriptor (`--json /dev/stdout >> log`) is appended to, as the
    // shell's redirection would be. Opening a FIFO waits for its reader; a signal ends the wait.
    const int append = kind == DestinationKind::kRegular ? O_APPEND : 0;
    fd_ = ::open(destination.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC | append);
    if (fd_ < 0) {
      *error = errno == EINTR && interrupted() ? "interrupted (signal " + std::to_string(interrupt_signal()) +
                                                     ") while waiting for a reader of " + destination
                                               : "cannot open " + destination + " for writing: " + errno_text();
      return false;
    }
    return true;
  }
  direct_ = false;
  const std::size_t slash = destination.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : destination.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? destination : destination.substr(slash + 1);
  const int fd = create_temp_file(dir, name, &temp_);
  if (fd < 0) {
    *error = "cannot create a file in " + (dir.empty() ? std::string(".") : dir) + " for " + destination + ": " +
             errno_text();
    return false;
  }
  fd_ = fd;
  return true;
}

// Unbuffered, straight to the descriptor: a write that a signal interrupts (a pipe whose reader
// has paused) is resumed where it stopped, which stdio cannot do (it drops the unwritten part).
bool OutputFile::write(const void* data, std::size_t size, std::string* error) {
  if (fd_ < 0) {
    failed_ = true;
    *error = "cannot write " + destination_ + ": not open";
    return false;
  }
  const char* at = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd_, at, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      failed_ = true;
      *error = "cannot write " + destination_ + ": " + (n < 0 ? errno_text() : std::string("nothing written"));
      return false;
    }
    at += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

void OutputFile::close_descriptor() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void OutputFile::release_stream() { close_descriptor(); }

// No fsync: the rename makes the output appear whole to every reader even if the process dies;
// surviving a power cut is not promised (and an fsync per annotated image would cost a run over
// a large directory dearly).
bool OutputFile::commit(std::string* error) {
  if (failed_) {
    *error = "cannot write " + destination_ + ": an earlier write failed";
    abandon();
    return false;
  }
  // close() reports what the file system only learns late (quota, NFS); EINTR still closes it.
  if (fd_ >= 0 && ::close(fd_) != 0 && errno != EINTR) {
    fd_ = -1;
    *error = "cannot write " + destination_ + ": " + errno_text();
    abandon();
    return false;
  }
  fd_ = -1;
  if (!direct_ && !temp_.empty()) {
    if (std::rename(temp_.c_str(), destination_.c_str()) != 0) {
      *error = "cannot rename the finished output to " + destination_ + ": " + errno_text();
      abandon();
      return false;
    }
    forget(temp_);
    temp_.clear();
  }
  direct_ = false;
  return true;
}

void OutputFile::abandon() {
  close_descriptor();
  if (!temp_.empty()) {
    unlink(temp_.c_str());
    forget(temp_);
    temp_.clear();
  }
  direct_ = false;
}

bool write_file_atomically(const std::string& path, const std::string& content, std::string* error) {
  OutputFile out;
  return out.open(path, error) && out.write(content.data(), content.size(), error) && out.commit(error);
}

}  // namespace ubd::cli
