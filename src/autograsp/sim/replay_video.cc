// TrialReplay::WriteVideo: every kept frame rendered headless and piped as raw
// RGB into the ffmpeg program (Debian `ffmpeg`), which encodes H.264. The
// program rather than FFmpeg's libraries: one well-known command line instead
// of a few hundred lines of codec, muxer and colour-conversion set-up.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

#include "autograsp/sim/offscreen_renderer_internal.h"
#include "autograsp/sim/trial_replay_internal.h"

namespace autograsp::sim {
namespace {

/// The program's path: `name` itself if it has a slash, else the first
/// executable of that name on PATH; empty if none.
std::string FindProgram(const std::string& name) {
  if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

/// The encoder as a child process reading raw frames on its stdin.
class Encoder {
 public:
  /// Starts `program` with `args`; false if the pipe or the fork fails.
  bool Start(const std::string& program, const std::vector<std::string>& args) {
    int fds[2];
    if (pipe(fds) != 0) return false;
    pid_ = fork();
    if (pid_ < 0) {
      close(fds[0]);
      close(fds[1]);
      return false;
    }
    if (pid_ == 0) {
      dup2(fds[0], STDIN_FILENO);
      close(fds[0]);
      close(fds[1]);
      std::vector<char*> argv;
      argv.push_back(const_cast<char*>(program.c_str()));
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(program.c_str(), argv.data());
      _exit(127);
    }
    close(fds[0]);
    fd_ = fds[1];
    // A dead encoder must fail the write (EPIPE), not kill this process: block
    // SIGPIPE on this thread while writing, and swallow the pending one after.
    sigset_t pipe_set;
    sigemptyset(&pipe_set);
    sigaddset(&pipe_set, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_set, &old_mask_);
    return true;
  }
  /// Writes all of `bytes`; false once the encoder has gone.
  bool Write(const unsigned char* bytes, size_t size) {
    while (size > 0) {
      const ssize_t n = write(fd_, bytes, size);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      bytes += n;
      size -= static_cast<size_t>(n);
    }
    return true;
  }
  /// Closes its input and waits; its exit status (-1 if it did not exit).
  int Finish() {
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    sigset_t pipe_set;
    sigemptyset(&pipe_set);
    sigaddset(&pipe_set, SIGPIPE);
    const timespec zero{0, 0};
    while (sigtimedwait(&pipe_set, nullptr, &zero) > 0) {
    }
    pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  ~Encoder() {
    if (pid_ > 0) Finish();
  }

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
  sigset_t old_mask_{};
};

/// The name of the stage running at time t (the latest one to start), or "".
std::string StageAt(const std::vector<ReplayStage>& stages, double t) {
  std::string name;
  for (const ReplayStage& s : stages) {
    if (s.start_s <= t && t < s.end_s) name = s.name;
  }
  return name;
}

}  // namespace

Status TrialReplay::WriteVideo(const std::string& path, const ReplayVideoOptions& options,
                               const std::vector<ReplayStage>& stages) const {
  AG_RETURN_IF_ERROR(options.Check());
  const mjModel* m = impl_->m;
  const ReplayFrames& fr = impl_->frames;
  if (fr.size() == 0) return InvalidInput(path + ": the replay has no frames");
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  if (options.camera.empty()) {
    cam.type = mjCAMERA_FREE;
    for (int k = 0; k < 3; ++k) {
      cam.lookat[k] = options.look_at_W ? (*options.look_at_W)[k] : m->stat.center[k];
    }
    cam.distance = options.distance_m > 0 ? options.distance_m : m->stat.extent;
    cam.azimuth = options.azimuth_deg;
    cam.elevation = options.elevation_deg;
  } else {
    cam.type = mjCAMERA_FIXED;
    cam.fixedcamid = mj_name2id(m, mjOBJ_CAMERA, options.camera.c_str());
    if (cam.fixedcamid < 0) {
      return InvalidInput("ReplayVideoOptions.camera: the model has no camera " + options.camera);
    }
  }
  const std::string program = FindProgram(options.ffmpeg);
  if (program.empty()) {
    return NotFound(path + ": the video encoder " + options.ffmpeg +
                    " is not installed (Debian package ffmpeg)");
  }
  auto renderer = internal::OffscreenRenderer::Create(m, options.width, options.height);
  if (!renderer.ok()) return renderer.status();

  const std::string tmp = path + ".tmp";
  std::ostringstream rate;
  rate << 1.0 / fr.period_s;
  const std::vector<std::string> args = {
      "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s",
      std::to_string(options.width) + "x" + std::to_string(options.height), "-r", rate.str(), "-i",
      "-",
      // OpenGL reads rows bottom-up.
      "-vf", "vflip", "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", std::to_string(options.crf),
      "-movflags", "+faststart", "-f", "mp4", tmp};
  Encoder encoder;
  if (!encoder.Start(program, args)) return Internal(path + ": cannot start " + program);

  mjData* d = mj_makeData(m);
  std::vector<unsigned char> rgb(static_cast<size_t>(options.width) * options.height * 3);
  Status failed = Status::Ok();
  for (int f = 0; f < fr.size() && failed.ok(); ++f) {
    impl_->SetFrame(d, f);
    char clock[32];
    std::snprintf(clock, sizeof clock, "t = %.2f s", fr.time_s[f]);
    failed = (*renderer)->RenderView(m, d, cam, StageAt(stages, fr.time_s[f]), clock, rgb.data());
    if (failed.ok() && !encoder.Write(rgb.data(), rgb.size())) {
      failed = Internal(path + ": " + program + " stopped reading frames (its messages above)");
    }
  }
  mj_deleteData(d);
  const int exit_status = encoder.Finish();
  std::error_code ec;
  if (failed.ok() && exit_status != 0) {
    failed = Internal(path + ": " + program + " exited with status " + std::to_string(exit_status) +
                      " (its messages above)");
  }
  if (!failed.ok()) {
    std::filesystem::remove(tmp, ec);
    return failed;
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) return Internal(path + ": rename failed: " + ec.message());
  return Status::Ok();
}

}  // namespace autograsp::sim
