#include "binpick/bench/results_page.hpp"

#include <algorithm>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "binpick/io/html.hpp"

namespace binpick::bench {
namespace {

using io::html_escape;

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), std::string::npos, suffix) == 0;
}

constexpr const char* kStyle = R"(
body { font: 15px/1.45 system-ui, sans-serif; margin: 0 auto; max-width: 1320px; padding: 0 24px 48px; color: #1d1d1f; }
header { border-bottom: 1px solid #ccc; margin-bottom: 12px; }
nav a { margin-right: 14px; }
h1 { font-size: 26px; } h2 { font-size: 21px; margin-top: 34px; border-bottom: 1px solid #ddd; } h3 { font-size: 17px; }
code { font-size: 13px; background: #f3f3f5; padding: 1px 4px; border-radius: 3px; word-break: break-all; }
table { border-collapse: collapse; margin: 10px 0; font-size: 13px; font-variant-numeric: tabular-nums; }
th, td { border: 1px solid #d0d0d5; padding: 3px 7px; } th { background: #f0f0f4; } tr:nth-child(even) td { background: #fafafc; }
.scroll { overflow-x: auto; }
figure { display: inline-block; margin: 6px 10px 14px 0; vertical-align: top; }
figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 13px; color: #555; }
.grid { display: grid; grid-template-columns: repeat(auto-fill, minmax(560px, 1fr)); gap: 12px; }
.grid figure { margin: 0; } .grid img { width: 100%; } .pictures img { max-width: 640px; }
video { width: 640px; max-width: 100%; border: 1px solid #ddd; }
.missing { outline: 3px solid #c00; min-width: 120px; min-height: 40px; }
#media-status { font-size: 13px; color: #555; }
)";

// Marks what fails to load; the browser test reads <html data-media>.
constexpr const char* kScript = R"(
window.addEventListener('load', function () {
  var media = Array.prototype.slice.call(document.querySelectorAll('img, video'));
  var pending = media.length, failed = [];
  var status = document.getElementById('media-status');
  function report() {
    var text = failed.length ? 'failed: ' + failed.join(' ') : 'all ' + media.length + ' loaded';
    document.documentElement.setAttribute('data-media', text);
    if (status) status.textContent = failed.length ? 'Did not load: ' + failed.join(', ')
                                                    : 'All ' + media.length + ' pictures and videos loaded.';
  }
  function done(el, ok) {
    if (!ok) { failed.push(el.getAttribute('src')); el.classList.add('missing'); }
    if (--pending === 0) report();
  }
  if (!media.length) { report(); return; }
  media.forEach(function (el) {
    if (el.tagName === 'IMG') { done(el, el.complete && el.naturalWidth > 0); return; }
    if (el.error) { done(el, false); return; }
    if (el.readyState >= 1) { done(el, true); return; }
    el.addEventListener('loadedmetadata', function () { done(el, true); }, { once: true });
    el.addEventListener('error', function () { done(el, false); }, { once: true });
  });
});
)";

std::string text_of(const io::OutputSet& files, const std::string& name) {
  for (const auto& [path, bytes] : files.files())
    if (path == name) return std::string(bytes.begin(), bytes.end());
  return "";
}

std::string figure(const std::string& src, const std::string& caption, const std::string& link = "") {
  std::string img = "<img src=\"" + html_escape(src) + "\" alt=\"" + html_escape(caption) + "\" loading=\"eager\">";
  if (!link.empty()) img = "<a href=\"" + html_escape(link) + "\">" + img + "</a>";
  return "<figure>" + img + "<figcaption>" + html_escape(caption) + "</figcaption></figure>\n";
}

// Markdown as HTML, its tables in scrolling boxes (the wide ones).
std::string markdown_section(const std::string& id, const std::string& markdown) {
  std::string html = io::markdown_to_html(markdown);
  for (std::size_t i = html.find("<table>"); i != std::string::npos; i = html.find("<table>", i)) {
    html.insert(i, "<div class=\"scroll\">");
    i = html.find("</table>", i);
    if (i == std::string::npos) break;
    i += std::string("</table>").size();
    html.insert(i, "</div>");
  }
  return "<section id=\"" + id + "\">\n" + html + "</section>\n";
}

}  // namespace

std::string results_page(const Sweep& sweep, const io::OutputSet& files, const std::vector<std::string>& present) {
  std::set<std::string> names(present.begin(), present.end());
  for (const auto& f : files.files()) names.insert(f.first);
  std::vector<std::string> videos;
  for (const auto& n : names)
    if (n.find('/') == std::string::npos && ends_with(n, ".mp4")) videos.push_back(n);
  const auto has = [&](const std::string& n) { return names.count(n) > 0; };

  std::string version, commit, command, configuration_id;
  if (has("experiments.json")) {
    const nlohmann::json info = nlohmann::json::parse(text_of(files, "experiments.json"));
    version = info.value("version", "");
    commit = info.value("git_commit", "");
    command = info.value("command", "");
    configuration_id = info.value("configuration_id", "");
  }

  std::vector<std::pair<std::string, std::string>> sections;  // id, heading
  std::string body;
  // A Markdown file of the report as a section of its own, where it is one.
  const auto markdown = [&](const std::string& id, const std::string& heading, const std::string& file) {
    if (!has(file)) return;
    sections.push_back({id, heading});
    body += markdown_section(id, text_of(files, file));
  };
  // What people look at first: the plots (in the report's order, PNG
  // shown, SVG linked) and the video, then the tables.
  std::string plots;
  for (const auto& [n, bytes] : files.files())
    if (starts_with(n, "plots/") && ends_with(n, ".png")) {
      const std::string stem = n.substr(6, n.size() - 10);
      const std::string svg = "plots/" + stem + ".svg";
      plots += figure(n, stem + (has(svg) ? " (click for the SVG)" : ""), has(svg) ? svg : "");
    }
  if (!plots.empty()) {
    sections.push_back({"plots", "Plots"});
    body += "<section id=\"plots\">\n<h2>Plots</h2>\n<div class=\"grid\">\n" + plots + "</div>\n</section>\n";
  }

  if (!videos.empty()) {
    sections.push_back({"video", "Video"});
    body += "<section id=\"video\">\n<h2>The first run</h2>\n";
    // Its poster: the first experiment's scene, the first run's.
    const std::string poster =
        sweep.experiments.empty() ? "" : "pictures/" + sweep.experiments.front().name + "__scene.png";
    for (const auto& v : videos)
      body += "<figure><video controls preload=\"metadata\"" +
              (has(poster) ? " poster=\"" + html_escape(poster) + "\"" : std::string()) + " src=\"" + html_escape(v) +
              "\"></video><figcaption>" + html_escape(v) +
              ": the first run, side view, 15 frames per simulated second</figcaption></figure>\n";
    body += "</section>\n";
  }

  markdown("tables", "Tables", "tables.md");
  markdown("objects", "Objects alone", "objects.md");

  // Each experiment's pictures: the scene, then each planner's first plan.
  std::string pictures;
  std::set<std::string> shown;
  for (const auto& e : sweep.experiments) {
    const std::string prefix = "pictures/" + e.name + "__";
    std::vector<std::string> mine;
    if (has(prefix + "scene.png")) mine.push_back(prefix + "scene.png");
    for (const auto& p : e.planners)
      if (has(prefix + p.name + ".png")) mine.push_back(prefix + p.name + ".png");
    if (mine.empty()) continue;
    pictures += "<h3 id=\"" + html_escape(e.name) + "\">" + html_escape(e.title.empty() ? e.name : e.title) + "</h3>\n";
    for (const auto& m : mine) {
      shown.insert(m);
      const std::string what = m.substr(prefix.size(), m.size() - prefix.size() - 4);
      pictures += figure(m, what == "scene" ? "the scene before the first attempt (side view, the camera's view)"
                                            : what + ": the first plan's stages");
    }
  }
  std::string others;
  for (const auto& n : names)
    if (starts_with(n, "pictures/") && ends_with(n, ".png") && !shown.count(n)) others += figure(n, n.substr(9));
  if (!others.empty()) pictures += "<h3>Other pictures</h3>\n" + others;
  if (!pictures.empty()) {
    sections.push_back({"pictures", "Scenes and stages"});
    body += "<section id=\"pictures\" class=\"pictures\">\n<h2>Scenes and stages</h2>\n" + pictures + "</section>\n";
  }

  markdown("gap", "The gap", "gap.md");
  markdown("sweep", "Every experiment", "sweep.md");

  // The logs and the plan, linked.
  const std::vector<std::pair<std::string, std::string>> logs = {
      {"attempts.csv", "one line per attempt"},
      {"attempts.jsonl", "the same as JSON lines"},
      {"runs.csv", "one line per run: NoT, OP, MT, alpha, beta"},
      {"samples.csv", "per run and object seen in its first frame: where the first plan's sampled poses went"},
      {"objects_attempts.csv", "the attempts of the objects alone"},
      {"tables.md", "the tables as Markdown"},
      {"gap.md", "the gap to the paper as Markdown"},
      {"sweep.md", "every experiment and planner as Markdown"},
      {"objects.md", "the objects alone as Markdown"},
      {"experiments.json", "the configuration, written once"},
  };
  std::string list;
  for (const auto& [file, what] : logs)
    if (has(file))
      list += "<li><a href=\"" + file + "\">" + file + "</a>: " + html_escape(what) + "</li>\n";
  list += "<li><a href=\"sweep.json\">sweep.json</a>: the plan (binpick sweep --resume reads it)</li>\n";
  list += "<li><a href=\"runs/\">runs/</a>: one record per run (binpick report reads them)</li>\n";
  sections.push_back({"logs", "Logs"});
  body += "<section id=\"logs\">\n<h2>Logs</h2>\n<ul>\n" + list + "</ul>\n</section>\n";

  std::string nav;
  for (const auto& [id, heading] : sections) nav += "<a href=\"#" + id + "\">" + html_escape(heading) + "</a>";

  std::string page = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                     "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
                     "<title>binpick results</title>\n<style>" +
                     std::string(kStyle) + "</style>\n</head>\n<body>\n<header>\n<h1>binpick results</h1>\n<p>";
  page += "binpick " + html_escape(version) + ", commit <code>" + html_escape(commit) + "</code><br>command: <code>" +
          html_escape(command) + "</code><br>configuration: <code>" + html_escape(configuration_id) +
          "</code> (<a href=\"experiments.json\">experiments.json</a>)</p>\n";
  page += "<nav>" + nav + "</nav>\n<p id=\"media-status\"></p>\n</header>\n";
  page += body;
  page += "<script>" + std::string(kScript) + "</script>\n</body>\n</html>\n";
  return page;
}

}  // namespace binpick::bench
