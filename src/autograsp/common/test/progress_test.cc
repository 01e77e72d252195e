// ProgressReporter: the line's known figures, and when it is drawn on a
// terminal and in a log, with an injected clock and a memory stream.
#include "autograsp/common/progress.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace ag = autograsp;

namespace {

// What the reporter wrote, through a temporary file.
class Captured {
 public:
  Captured() : f_(std::tmpfile()) {}
  ~Captured() {
    if (f_) std::fclose(f_);
  }
  std::FILE* file() { return f_; }
  std::string Text() {
    std::fflush(f_);
    std::rewind(f_);
    std::string s;
    for (int c; (c = std::fgetc(f_)) != EOF;) s += static_cast<char>(c);
    return s;
  }

 private:
  std::FILE* f_;
};

int Count(const std::string& s, const std::string& what) {
  int n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST(ProgressReporter, FormatsCountPercentRateAndEta) {
  // 37 of 100 in 17.62 s: 2.10 per s, 63 left: 30 s.
  EXPECT_EQ(ag::ProgressReporter::Format(37, 100, 17.62, "images", "ok 35"),
            "[ 37/100]  37% | 2.10 images/s | ETA 0:30 | ok 35");
  // Nothing done yet: no rate, no ETA.
  EXPECT_EQ(ag::ProgressReporter::Format(0, 20, 3, "trials", ""),
            "[ 0/20]   0% | -- trials/s | ETA --");
  // 1 of 1000 after 5 s: 0.20 per s, 999 left: 4995 s = 1:23:15.
  EXPECT_EQ(ag::ProgressReporter::Format(1, 1000, 5, "tries", ""),
            "[   1/1000]   0% | 0.20 tries/s | ETA 1:23:15");
  // Fast: one decimal from 10 per s on; done is clamped into [0, total].
  EXPECT_EQ(ag::ProgressReporter::Format(500, 100, 2, "x", ""),
            "[100/100] 100% | 50.0 x/s | ETA 0:00");
}

TEST(ProgressReporter, LogsALinePerTenthAndTheEndWhenNotATerminal) {
  Captured out;
  double t = 0;
  {
    ag::ProgressReporter p("images", 95, {}, out.file(), [&] { return t; });
    for (int done = 1; done <= 95; ++done) {
      t += 0.5;
      p.Update(done);
    }
    p.Note("image 7: missed");
  }
  const std::string s = out.Text();
  // 10 % steps of 95: at 10, 19, 29, ..., 86 (9 lines), then 95 (100 %).
  EXPECT_EQ(Count(s, "\n"), 11) << s;
  EXPECT_EQ(Count(s, "\r"), 0);
  EXPECT_NE(s.find("[95/95] 100% | 2.00 images/s | ETA 0:00\n"), std::string::npos) << s;
  EXPECT_NE(s.find("image 7: missed\n"), std::string::npos);
}

TEST(ProgressReporter, RewritesOneLineOnATerminalAtMostEveryInterval) {
  Captured out;
  double t = 0;
  ag::ProgressReporter::Options o;
  o.terminal = true;
  o.min_interval_s = 1.0;
  ag::ProgressReporter p("trials", 10, o, out.file(), [&] { return t; });
  for (int done = 1; done <= 10; ++done) {
    t += 0.3;  // a redraw every 4th update (1.2 s), and the last
    p.Update(done, "ok " + std::to_string(done));
    if (done == 5) p.Note("trial 5: FAIL timeout");
  }
  p.Finish();
  p.Finish();  // idempotent
  const std::string s = out.Text();
  // Draws: at 1 (the first), 5 (1.2 s after), 9, 10 (the last), the note's
  // redraw and Finish's: 6 carriage returns before lines, one more to clear.
  EXPECT_EQ(Count(s, "\r["), 6) << s;
  EXPECT_EQ(Count(s, "\n"), 2) << s;  // the note's line and the end
  EXPECT_NE(s.find("\r\033[Ktrial 5: FAIL timeout\n"), std::string::npos) << s;
  EXPECT_EQ(s.substr(s.size() - 1), "\n");
  EXPECT_NE(s.rfind("[10/10] 100%"), std::string::npos);
}
