// The results page in a real browser: Debian's Chromium, headless, opens the
// index.html that the reproduce_quick test wrote (`binpick reproduce --quick`),
// as a user opening the folder would: every picture, plot and video loads, the
// tables show tables.md's numbers, and a screenshot is kept to look at
// (build/artifacts/results_page.png).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace {

namespace fs = std::filesystem;

const fs::path kResults = BINPICK_RESULTS_DIR;
const fs::path kArtifacts = BINPICK_ARTIFACTS_DIR;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Chromium on PATH, or "" (the test then fails saying how to install it).
std::string chromium() {
  for (const char* name : {"chromium", "chromium-browser"}) {
    const std::string probe = std::string("command -v ") + name + " > /dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) return name;
  }
  return "";
}

class ResultsPage : public ::testing::Test {
 protected:
  void SetUp() override {
    browser_ = chromium();
    ASSERT_FALSE(browser_.empty()) << "no chromium on PATH: ./tools/install_deps.sh --test installs Debian's";
    ASSERT_TRUE(fs::is_regular_file(kResults / "index.html"))
        << (kResults / "index.html") << " is missing: the reproduce_quick test writes it";
    profile_ = fs::temp_directory_path() / ("binpick_chromium_" + std::to_string(::getpid()) + "_" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(profile_);
    fs::create_directories(profile_);
  }
  void TearDown() override { fs::remove_all(profile_); }

  // Runs headless Chromium on the page with `what` (--dump-dom, or
  // --screenshot=...), its stdout to `out`; the exit status.
  int open_page(const std::string& what, const fs::path& out) const {
    const std::string command = "timeout 240 " + browser_ +
                                " --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --mute-audio"
                                " --no-first-run --hide-scrollbars --user-data-dir=" +
                                profile_.string() + " --virtual-time-budget=20000 " + what + " 'file://" +
                                fs::absolute(kResults / "index.html").string() + "' > '" + out.string() + "' 2> '" +
                                (profile_ / "stderr.txt").string() + "'";
    return std::system(command.c_str());
  }
  std::string stderr_text() const { return slurp(profile_ / "stderr.txt"); }

  std::string browser_;
  fs::path profile_;
};

// The numbers of each table, in order: from Markdown rows ("| a | b |") or
// from HTML cells (tags dropped).
std::vector<std::vector<std::string>> numbers_of_tables(const std::vector<std::string>& tables) {
  static const std::regex number(R"(-?[0-9]+(\.[0-9]+)?)");
  std::vector<std::vector<std::string>> out;
  for (const auto& t : tables) {
    std::vector<std::string> n;
    for (auto it = std::sregex_iterator(t.begin(), t.end(), number); it != std::sregex_iterator(); ++it)
      n.push_back(it->str());
    out.push_back(n);
  }
  return out;
}

std::vector<std::string> markdown_tables(const std::string& md) {
  static const std::regex separator(R"(^\|[ :|-]+\|$)");
  std::vector<std::string> tables;
  std::istringstream in(md);
  std::string line, current;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '|') {
      if (!std::regex_match(line, separator)) current += line + "\n";
    } else if (!current.empty()) {
      tables.push_back(current);
      current.clear();
    }
  }
  if (!current.empty()) tables.push_back(current);
  return tables;
}

std::vector<std::string> html_tables(const std::string& html) {
  static const std::regex tag("<[^>]*>");
  std::vector<std::string> tables;
  for (std::size_t i = html.find("<table>"); i != std::string::npos; i = html.find("<table>", i)) {
    const std::size_t end = html.find("</table>", i);
    if (end == std::string::npos) break;
    // Cells apart, tags dropped: what the reader sees.
    std::string text = std::regex_replace(html.substr(i, end - i), tag, " ");
    tables.push_back(text);
    i = end;
  }
  return tables;
}

TEST(ResultsPageFiles, TheReproduceFolderHasThePageAndWhatItShows) {
  const std::string page = slurp(kResults / "index.html");
  ASSERT_FALSE(page.empty()) << (kResults / "index.html");
  static const std::regex source(R"re((?:src|poster)="([^"]+)")re");
  int n = 0;
  for (auto it = std::sregex_iterator(page.begin(), page.end(), source); it != std::sregex_iterator(); ++it, ++n)
    EXPECT_TRUE(fs::is_regular_file(kResults / (*it)[1].str())) << (*it)[1].str();
  EXPECT_GT(n, 10);
  EXPECT_NE(page.find("src=\"first_run.mp4\""), std::string::npos) << "no video of the first run on the page";
}

TEST_F(ResultsPage, EveryPicturePlotAndVideoLoadsInChromium) {
  const fs::path dom = profile_ / "dom.html";
  ASSERT_EQ(open_page("--dump-dom", dom), 0) << stderr_text();
  const std::string html = slurp(dom);
  const std::string page = slurp(kResults / "index.html");
  int media = 0;
  for (const std::string tag : {"<img ", "<video "})
    for (std::size_t i = page.find(tag); i != std::string::npos; i = page.find(tag, i + 1)) ++media;
  ASSERT_GT(media, 10);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(html, m, std::regex(R"re(<html[^>]*data-media="([^"]*)")re")))
      << "the page's script did not finish: " << html.substr(0, 400);
  EXPECT_EQ(m[1].str(), "all " + std::to_string(media) + " loaded");
}

TEST_F(ResultsPage, TheTablesShowTheNumbersOfTablesMd) {
  const fs::path dom = profile_ / "dom.html";
  ASSERT_EQ(open_page("--dump-dom", dom), 0) << stderr_text();
  const std::string html = slurp(dom);
  const std::size_t begin = html.find("<section id=\"tables\">");
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = html.find("</section>", begin);
  const auto shown = numbers_of_tables(html_tables(html.substr(begin, end - begin)));
  const auto written = numbers_of_tables(markdown_tables(slurp(kResults / "tables.md")));
  ASSERT_GE(written.size(), 4u);  // Tables I, II, III and the failure reasons
  ASSERT_EQ(shown.size(), written.size());
  for (std::size_t t = 0; t < written.size(); ++t) {
    EXPECT_GT(written[t].size(), 10u) << "table " << t;
    EXPECT_EQ(shown[t], written[t]) << "table " << t;
  }
}

TEST_F(ResultsPage, AScreenshotIsKeptToLookAt) {
  fs::create_directories(kArtifacts);
  const fs::path shot = kArtifacts / "results_page.png";
  fs::remove(shot);
  ASSERT_EQ(open_page("--window-size=1280,2400 --screenshot=" + shot.string(), profile_ / "out.txt"), 0)
      << stderr_text();
  const cv::Mat image = cv::imread(shot.string());
  ASSERT_FALSE(image.empty()) << shot;
  EXPECT_EQ(image.cols, 1280);
  EXPECT_EQ(image.rows, 2400);
  cv::Scalar mean, stddev;
  cv::meanStdDev(image, mean, stddev);
  EXPECT_GT(stddev[0], 20.0) << "a blank page";
  std::cout << "screenshot: " << shot.string() << "\n";
}

}  // namespace
