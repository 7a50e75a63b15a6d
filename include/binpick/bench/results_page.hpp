// index.html of a results folder: one page to look at, opened from the
// folder itself with no network (inline CSS and script; the folder's own
// pictures, plots and video).
#pragma once

#include <string>
#include <vector>

#include "binpick/bench/sweep.hpp"
#include "binpick/io/results_io.hpp"

namespace binpick::bench {

/// The page of a report: the provenance and configuration id (from
/// experiments.json), tables.md, the plots (PNG, each linked to its SVG),
/// the videos, each experiment's scene and stage pictures (pictures/), gap.md,
/// objects.md and sweep.md rendered from their Markdown, and links to the
/// logs. `files`: the report's files (report_files); `present`: the other
/// files the folder holds for it, relative to it (pictures/*.png, *.mp4 at
/// its top). A small inline script
/// marks each picture or video that fails to load and sets
/// <html data-media="..."> to "all N loaded" or "failed: names".
std::string results_page(const Sweep& sweep, const io::OutputSet& files, const std::vector<std::string>& present);

}  // namespace binpick::bench
