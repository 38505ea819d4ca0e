#include "output/video.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <system_error>

#include "base/error.h"
#include "image/image_file.h"
#include "image/image_module.h"
#include "output/atomic_file.h"
#include "output/frame_writer.h"

extern char** environ;

namespace pathcast::output {
namespace fs = std::filesystem;

namespace {

std::string reason(int err) { return std::system_category().message(err); }

[[noreturn]] void video_error(const fs::path& output, const std::string& what) {
  throw Error(ExitCode::CantCreate, "cannot encode video '" + output.string() + "': " + what);
}

struct Rgb8Frame {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

// A frame file as 8-bit sRGB RGB: PNG as stored, EXR through to_srgb8.
// Read by the image module (image/image_file.h).
Rgb8Frame read_rgb8(const fs::path& file) {
  std::string why;
  const auto in = image::ImageFile::open(file.string(), PC_OPEN_READER, &why);
  const auto fail = [&] {
    throw Error(ExitCode::NoInput, "cannot read frame '" + file.string() + "' for the video: " + why);
  };
  if (!in) fail();
  const image::ImageInfo& spec = in->info();
  Rgb8Frame f{spec.width, spec.height, {}};
  const int nc = spec.channels;
  if (std::string(spec.format_name) == "openexr") {
    const int r = spec.r, g = spec.g, b = spec.b;
    if (r < 0 || g < 0 || b < 0) {
      throw Error(ExitCode::NoInput, "frame '" + file.string() + "' has no R, G, B channels for the video");
    }
    std::vector<float> all;
    if (!in->read_float(0, nc, all, &why)) fail();
    std::vector<float> rgb(static_cast<std::size_t>(f.width) * f.height * 3);
    for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i) {
      rgb[3 * i] = all[nc * i + r];
      rgb[3 * i + 1] = all[nc * i + g];
      rgb[3 * i + 2] = all[nc * i + b];
    }
    f.rgb = to_srgb8(rgb.data(), f.width, f.height, 3);
  } else {
    // PNG (or any 8-bit image): take the first three channels, grey replicated.
    std::vector<std::uint8_t> all;
    if (!in->read_u8(0, nc, all, &why)) fail();
    f.rgb.resize(static_cast<std::size_t>(f.width) * f.height * 3);
    for (std::size_t i = 0, n = f.rgb.size() / 3; i < n; ++i)
      for (int c = 0; c < 3; ++c) f.rgb[3 * i + c] = all[nc * i + (c < nc ? c : 0)];
  }
  return f;
}

// The last few non-empty lines of ffmpeg's stderr, joined on one line.
std::string tail_lines(int fd, std::size_t max_lines) {
  std::string text;
  char buf[4096];
  off_t off = 0;
  for (;;) {
    const ssize_t n = ::pread(fd, buf, sizeof buf, off);
    if (n <= 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    off += n;
  }
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) lines.push_back(line);
    start = end + 1;
  }
  std::string out;
  for (std::size_t i = lines.size() > max_lines ? lines.size() - max_lines : 0; i < lines.size(); ++i) {
    if (!out.empty()) out += " | ";
    out += lines[i];
  }
  return out.empty() ? "(no output on stderr)" : out;
}

// Owns the descriptors of one ffmpeg run and reaps the child on every path.
class FfmpegRun {
 public:
  ~FfmpegRun() {
    if (in_ >= 0) ::close(in_);
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      wait();
    }
    if (log_ >= 0) ::close(log_);
  }
  int in_ = -1;   // our end of the socket that is ffmpeg's stdin
  int log_ = -1;  // memfd holding ffmpeg's stderr
  pid_t pid_ = -1;

  // Returns the wait status.
  int wait() {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return status;
  }
};

// Removes the temporary video unless it has been renamed into place.
struct TemporaryRemover {
  fs::path path;
  bool armed = true;
  ~TemporaryRemover() {
    if (armed) ::unlink(path.c_str());
  }
};

bool is_one_of(const std::string& s, std::initializer_list<const char*> options) {
  for (const char* o : options)
    if (s == o) return true;
  return false;
}

// Whether `ffmpeg -encoders` lists `encoder` (a line " V..... NAME  description").
// An ffmpeg that cannot be run or asked is given the benefit of the doubt:
// encode_video reports its failure with ffmpeg's own words.
bool ffmpeg_has_encoder(const std::string& ffmpeg, const std::string& encoder) {
  const int out = ::memfd_create("pathcast-ffmpeg-encoders", MFD_CLOEXEC);
  if (out < 0) return true;
  std::vector<std::string> args = {ffmpeg, "-hide_banner", "-nostdin", "-encoders"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, out, 1);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int err = ::posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) {
    ::close(out);
    return true;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::string text;
  char buf[4096];
  for (off_t off = 0;;) {
    const ssize_t n = ::pread(out, buf, sizeof buf, off);
    if (n <= 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    off += n;
  }
  ::close(out);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return true;
  return text.find(" " + encoder + " ") != std::string::npos;
}

}  // namespace

std::vector<std::string> ffmpeg_arguments(const VideoSettings& settings, int width, int height,
                                          const fs::path& output) {
  std::vector<std::string> args = {
      settings.ffmpeg, "-hide_banner", "-nostdin", "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt",
      "rgb24", "-video_size", fmt::format("{}x{}", width, height), "-framerate",
      fmt::format("{}", settings.fps), "-i", "pipe:0",
      // yuv420p needs even sizes: pad, never resample; BT.709 like HD video.
      "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2,scale=out_color_matrix=bt709:out_range=tv", "-c:v",
      std::string(encoder_name(settings.codec))};
  std::string ext = output.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const std::vector<std::string> quality = encoder_arguments(settings.codec, settings.crf, ext);
  args.insert(args.end(), quality.begin(), quality.end());
  args.insert(args.end(), {"-colorspace", "bt709", "-color_primaries", "bt709", "-color_trc", "bt709"});
  if (is_one_of(ext, {".mp4", ".mov", ".m4v"})) {
    args.insert(args.end(), {"-movflags", "+faststart"});
  }
  args.push_back(output.string());
  return args;
}

bool ffmpeg_available(const VideoSettings& settings) {
  const std::string& name = settings.ffmpeg;
  if (name.empty()) return false;
  auto executable = [](const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
  };
  if (name.find('/') != std::string::npos) return executable(name);
  // The search posix_spawnp does: PATH, or the system's default path when unset.
  const char* env = std::getenv("PATH");
  std::string path = env ? env : "/bin:/usr/bin";
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find(':', start), path.size());
    const std::string dir = path.substr(start, end - start);
    if (executable(fs::path(dir.empty() ? "." : dir) / name)) return true;
    start = end + 1;
  }
  return false;
}

void check_ffmpeg(const fs::path& output, const VideoSettings& settings) {
  if (!ffmpeg_available(settings))
    video_error(output, "'" + settings.ffmpeg +
                            "' not found in PATH; install ffmpeg (with libx264) to encode videos");
  const std::string encoder(encoder_name(settings.codec));
  if (!ffmpeg_has_encoder(settings.ffmpeg, encoder))
    video_error(output, "'" + settings.ffmpeg + "' has no " + encoder + " encoder for " +
                            std::string(to_string(settings.codec)) + " (see 'ffmpeg -encoders')");
  // The frames are read back through the image module: a broken install
  // fails here, before the first frame, not after the last.
  image::require_image_module();
}

void encode_video(const std::vector<fs::path>& frames, const fs::path& output,
                  const VideoSettings& settings) {
  if (frames.empty()) video_error(output, "no frames to encode");
  if (!(settings.fps > 0.0) || !std::isfinite(settings.fps)) {
    throw_usage_error("video: fps must be a positive number, got " + fmt::format("{}", settings.fps));
  }
  const Rgb8Frame first = read_rgb8(frames.front());
  ensure_directory(output.parent_path());
  // Keep the extension last: ffmpeg picks the container from it.
  fs::path tmp = temporary_path_for(output);
  tmp += output.extension();

  TemporaryRemover remover{tmp};  // declared before run: ffmpeg is stopped first
  FfmpegRun run;
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
    video_error(output, "socketpair: " + reason(errno));
  run.in_ = sv[0];
  run.log_ = ::memfd_create("pathcast-ffmpeg-stderr", MFD_CLOEXEC);
  if (run.log_ < 0) {
    ::close(sv[1]);
    video_error(output, "memfd_create: " + reason(errno));
  }

  const std::vector<std::string> args = ffmpeg_arguments(settings, first.width, first.height, tmp);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, sv[1], 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, run.log_, 2);
  const int spawn_err = ::posix_spawnp(&run.pid_, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(sv[1]);
  if (spawn_err != 0) {
    run.pid_ = -1;
    if (spawn_err == ENOENT) {
      video_error(output, "'" + settings.ffmpeg +
                              "' not found in PATH; install ffmpeg (with libx264) to encode videos");
    }
    video_error(output, "cannot start '" + settings.ffmpeg + "': " + reason(spawn_err));
  }

  bool pipe_broken = false;
  const int total = static_cast<int>(frames.size());
  for (std::size_t i = 0; i < frames.size() && !pipe_broken; ++i) {
    const Rgb8Frame f = i == 0 ? first : read_rgb8(frames[i]);
    if (f.width != first.width || f.height != first.height) {
      video_error(output, fmt::format("frame '{}' is {}x{}, but the first frame is {}x{}", frames[i].string(),
                                      f.width, f.height, first.width, first.height));
    }
    std::size_t done = 0;
    while (done < f.rgb.size()) {
      const ssize_t n = ::send(run.in_, f.rgb.data() + done, f.rgb.size() - done, MSG_NOSIGNAL);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        pipe_broken = true;  // ffmpeg exited early; its status and stderr say why
        break;
      }
      done += static_cast<std::size_t>(n);
    }
    if (!pipe_broken && settings.progress) settings.progress(static_cast<int>(i + 1), total);
  }
  ::close(run.in_);
  run.in_ = -1;
  const int status = run.wait();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string how = WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                              : "signal " + std::to_string(WTERMSIG(status));
    video_error(output, "ffmpeg failed (" + how + "): " + tail_lines(run.log_, 5));
  }
  if (pipe_broken) {
    video_error(output, "ffmpeg stopped reading its input: " + tail_lines(run.log_, 5));
  }

  // ffmpeg has closed the file; make it durable before it gets its name.
  const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const int err = errno;
    if (fd >= 0) ::close(fd);
    video_error(output, "fsync: " + reason(err));
  }
  ::close(fd);
  if (::rename(tmp.c_str(), output.c_str()) != 0) {
    const int err = errno;
    video_error(output, "rename of the temporary failed: " + reason(err));
  }
  remover.armed = false;
  const fs::path dir = output.parent_path().empty() ? fs::path(".") : output.parent_path();
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);  // best effort: the video is complete under its name already
    ::close(dfd);
  }
}

}  // namespace pathcast::output
