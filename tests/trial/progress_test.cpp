#include "binpick/trial/progress.hpp"

#include <chrono>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace binpick::trial {
namespace {

/// A temporary FILE* and what was written to it.
class TmpFile {
 public:
  TmpFile() : f_(std::tmpfile()) {}
  ~TmpFile() {
    if (f_ != nullptr) std::fclose(f_);
  }
  TmpFile(const TmpFile&) = delete;
  TmpFile& operator=(const TmpFile&) = delete;
  std::FILE* get() const { return f_; }
  std::string text() const {
    std::fflush(f_);
    std::rewind(f_);
    std::string s;
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f_)) > 0;) s.append(buf, n);
    std::fseek(f_, 0, SEEK_END);
    return s;
  }
  std::vector<std::string> lines() const {
    std::vector<std::string> out;
    std::istringstream in(text());
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  }

 private:
  std::FILE* f_;
};

TEST(Progress, FormatDuration) {
  EXPECT_EQ(Progress::format_duration(0), "0s");
  EXPECT_EQ(Progress::format_duration(12), "12s");
  EXPECT_EQ(Progress::format_duration(12.4), "12s");
  EXPECT_EQ(Progress::format_duration(59.4), "59s");
  EXPECT_EQ(Progress::format_duration(59.6), "1m00s");
  EXPECT_EQ(Progress::format_duration(65), "1m05s");
  EXPECT_EQ(Progress::format_duration(3599), "59m59s");
  EXPECT_EQ(Progress::format_duration(3600), "1h00m");
  EXPECT_EQ(Progress::format_duration(2 * 3600 + 3 * 60 + 10), "2h03m");
  EXPECT_EQ(Progress::format_duration(-5), "0s");
  EXPECT_EQ(Progress::format_duration(std::numeric_limits<double>::infinity()), "--");
}

TEST(Progress, LineShowsBarCountPercentEtaAndNote) {
  TmpFile f;
  Progress p(40, "table1", f.get(), 1);
  EXPECT_EQ(p.line(), "table1 [>                   ] 0/40   0%  ETA --");
  p.advance(12, "gdi #3 success");
  // 12/40 = 30%: 6 of 20 bar cells. The rate so far is a few microseconds.
  EXPECT_EQ(p.line(), "table1 [======>             ] 12/40  30%  ETA 0s  gdi #3 success");
  p.advance(28, "");
  EXPECT_EQ(p.line(), "table1 [====================] 40/40 100%  ETA 0s");
}

TEST(Progress, CountsBeyondTheTotalAndAGrowingTotal) {
  TmpFile f;
  Progress p(4, "run", f.get(), 1);
  p.advance(6, "");
  EXPECT_EQ(p.line(), "run [====================] 6/4 100%  ETA 0s");
  p.add_total(4);
  EXPECT_EQ(p.line(), "run [===============>    ] 6/8  75%  ETA 0s");
}

TEST(Progress, TerminalModeRedrawsOneLine) {
  TmpFile f;
  Progress p(3, "bar", f.get(), 1);
  p.advance(1, "a");
  p.advance(1, "b");
  const std::string text = f.text();
  EXPECT_EQ(text.find('\n'), std::string::npos) << "no line feed before finish()";
  EXPECT_EQ(text.rfind("\r", 0), 0u);
  EXPECT_NE(text.find("\rbar [======>             ] 1/3  33%"), std::string::npos);
  EXPECT_NE(text.find("\rbar [=============>      ] 2/3  66%"), std::string::npos);
  p.finish();
  const std::string done = f.text();
  ASSERT_FALSE(done.empty());
  EXPECT_EQ(done.back(), '\n');
  EXPECT_NE(done.find("\rbar [=============       ] 2/3  done in 0s"), std::string::npos);
}

TEST(Progress, PlainModeWritesAtEveryTenPercentStep) {
  TmpFile f;
  Progress p(100, "clear", f.get(), 0);
  p.line_interval_s = 1e9;  // no time-based lines
  for (int i = 0; i < 100; ++i) p.advance(1, "n" + std::to_string(i + 1));
  auto lines = f.lines();
  ASSERT_EQ(lines.size(), 10u);
  EXPECT_EQ(lines[0].rfind("clear: 10/100 (10%), elapsed 0s, ETA 0s, n10", 0), 0u) << lines[0];
  EXPECT_EQ(lines[4].rfind("clear: 50/100 (50%), elapsed 0s, ETA ", 0), 0u) << lines[4];
  EXPECT_EQ(lines[9], "clear: 100/100 (100%), elapsed 0s, ETA 0s, n100");
  p.finish();
  lines = f.lines();
  ASSERT_EQ(lines.size(), 11u);
  EXPECT_EQ(lines[10], "clear: 100/100, done in 0s");
  // finish() writes once.
  p.finish();
  EXPECT_EQ(f.lines().size(), 11u);
}

TEST(Progress, PlainModeThrottlesBetweenSteps) {
  TmpFile f;
  Progress p(1000, "slow", f.get(), 0);
  p.line_interval_s = 1e9;
  for (int i = 0; i < 99; ++i) p.advance(1, "");
  EXPECT_TRUE(f.text().empty()) << "99 of 1000 is below the first 10% step";
  p.line_interval_s = 0.0;  // every call is past the interval now
  p.advance(1, "x");
  p.advance(1, "y");
  const auto lines = f.lines();
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].rfind("slow: 100/1000 (10%), elapsed 0s, ETA ", 0), 0u);
  EXPECT_EQ(lines[1].rfind("slow: 101/1000 (10%), elapsed 0s, ETA ", 0), 0u);
  EXPECT_EQ(lines[1].substr(lines[1].size() - 3), ", y");
}

TEST(Progress, PlainModeWritesAfterTheIntervalPasses) {
  TmpFile f;
  Progress p(1000, "timed", f.get(), 0);
  p.line_interval_s = 0.05;
  p.advance(1, "");
  EXPECT_TRUE(f.text().empty());
  std::this_thread::sleep_for(std::chrono::milliseconds(80));
  p.advance(1, "late");
  const auto lines = f.lines();
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].rfind("timed: 2/1000 (0%), elapsed 0s, ETA ", 0), 0u) << lines[0];
  EXPECT_EQ(lines[0].substr(lines[0].size() - 6), ", late");
}

TEST(Progress, QuietWritesNothing) {
  TmpFile f;
  Progress p(10, "q", f.get(), 0, true);
  p.line_interval_s = 0;
  for (int i = 0; i < 10; ++i) p.advance(1, "x");
  p.finish();
  EXPECT_TRUE(f.text().empty());
  Progress t(10, "q", f.get(), 1, true);
  t.advance(5, "x");
  t.finish();
  EXPECT_TRUE(f.text().empty());
}

TEST(Progress, AutoDetectsThatAFileIsNotATerminal) {
  TmpFile f;
  Progress p(10, "auto", f.get());
  p.line_interval_s = 1e9;
  p.advance(5, "");
  EXPECT_EQ(f.lines().size(), 1u);
  EXPECT_EQ(f.text().find('\r'), std::string::npos);
}

TEST(Progress, IsSafeFromSeveralThreads) {
  TmpFile f;
  Progress p(4000, "mt", f.get(), 0);
  p.line_interval_s = 1e9;
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&p] {
      for (int i = 0; i < 1000; ++i) p.advance(1, "w");
    });
  }
  for (auto& t : threads) t.join();
  p.finish();
  const auto lines = f.lines();
  ASSERT_EQ(lines.size(), 11u);
  EXPECT_EQ(lines.back(), "mt: 4000/4000, done in 0s");
}

}  // namespace
}  // namespace binpick::trial
