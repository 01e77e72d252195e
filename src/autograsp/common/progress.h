#pragma once
/// Progress of a long command (eval, sweep, dataset) on a stream, usually
/// stderr. On a terminal: one line rewritten in place,
///
///   [ 37/100]  37% | 2.10 images/s | ETA 0:30 | <detail>
///
/// at most every min_interval_s; notes (a failed trial) are printed on lines
/// of their own above it. Not on a terminal (a log, a Slurm job): the same
/// line as plain text each time another log_every_percent of the work is done,
/// and the notes as they come. Rate and ETA from the elapsed wall time.
#include <cstdio>
#include <functional>
#include <string>

namespace autograsp {

class ProgressReporter {
 public:
  struct Options {
    bool terminal = false;        ///< rewrite one line ("\r") instead of logging lines
    double min_interval_s = 0.2;  ///< terminal: least time between redraws, s, >= 0
    int log_every_percent = 10;   ///< plain: a line per this share of the total, in [1, 100]
  };
  /// `unit` names what is counted ("images", "trials"), `total` > 0 of them.
  /// `clock` returns seconds (steady; injected by tests), default the steady clock.
  ProgressReporter(std::string unit, int total, const Options& options, std::FILE* out = stderr,
                   std::function<double()> clock = {});
  /// Changes the total (> 0; for a run that learns it from its first report).
  void SetTotal(int total) { total_ = total > 0 ? total : 1; }
  /// `done` of total finished; `detail` is shown after the ETA.
  void Update(int done, const std::string& detail = "");
  /// A line of its own (a failed trial), kept above the progress line.
  void Note(const std::string& line);
  /// Ends the terminal's progress line (draws the last state); idempotent.
  void Finish();
  ~ProgressReporter() { Finish(); }
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  /// The progress line (without "\r" or newline): count, percent, rate per
  /// second and ETA as m:ss (h:mm:ss beyond an hour); "--" for rate and ETA
  /// before anything is done or time has passed.
  static std::string Format(int done, int total, double elapsed_s, const std::string& unit,
                            const std::string& detail);

 private:
  void Draw(int done, const std::string& detail);

  std::string unit_;
  int total_;
  Options options_;
  std::FILE* out_;
  std::function<double()> clock_;
  double start_s_ = 0, last_draw_s_ = -1e300;
  int last_logged_step_ = 0;
  int done_ = 0;
  std::string detail_;
  bool line_open_ = false, finished_ = false, final_logged_ = false;
};

}  // namespace autograsp
