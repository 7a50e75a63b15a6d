#include "binpick/trial/method.hpp"

namespace binpick::trial {

PlanConfig Method::configure(PlanConfig plan) const {
  plan.planner = planner;
  if (gdi_score) plan.gdi.score = *gdi_score;
  return plan;
}

std::string to_string(Execution e) {
  switch (e) {
    case Execution::kOwn: return "own";
    case Execution::kGdi: return "gdi";
    case Execution::kOracle: return "oracle";
    case Execution::kLineLength: return "line_length";
  }
  return "?";
}

bool Method::pads_at_centre_of_mass() const {
  return execution == Execution::kOracle || (execution == Execution::kOwn && oracle);
}

AttemptConfig Method::configure(AttemptConfig attempt) const {
  switch (execution) {
    case Execution::kOwn:
      // The oracle and GDI+ plan the opening (the object's width as each
      // sees it): the gripper opens to it and the margin, not to its full
      // stroke.
      if (oracle || planner == PlannerKind::kGdiPlus) attempt.open_fully = false;
      break;
    case Execution::kGdi: attempt.open_fully = true; break;
    case Execution::kOracle: attempt.open_fully = false; break;
    case Execution::kLineLength:
      attempt.open_fully = false;
      attempt.opening_margin_m = 0.0;
      break;
  }
  return attempt;
}

std::uint64_t Method::stream() const {
  // 0x100 + the core planner, as before methods had names; the oracle its own.
  return oracle ? 0x140 : 0x100 + static_cast<std::uint64_t>(planner);
}

Method method_for(PlannerKind kind) {
  Method m;
  m.name = to_string(kind);
  m.planner = kind;
  switch (kind) {
    case PlannerKind::kRandom: m.description = "a random pixel of the object region, random angle"; break;
    case PlannerKind::kCentroid: m.description = "the object region's centroid, random angle"; break;
    case PlannerKind::kMinEigenAxis: m.description = "the centroid, closing along the region's minor axis"; break;
    case PlannerKind::kHighestPoint: m.description = "the highest point, closing along its patch's minor axis"; break;
    case PlannerKind::kGdi: m.description = "GDI as the plan configuration reads equation 2"; break;
    case PlannerKind::kGdiPlus:
      m.description = "GDI+: stages 1-4, then the metric gripper's margins (finger depth, room beside the fingers)";
      break;
  }
  return m;
}

std::vector<Method> all_methods() {
  std::vector<Method> out;
  for (PlannerKind kind : all_planners()) out.push_back(method_for(kind));  // GDI last
  Method max = method_for(PlannerKind::kGdi);
  max.name = "gdi_max";
  max.gdi_score = GdiScore::kMaxDeviation;
  max.description = "GDI, eq. 2 as printed (max deviation)";
  out.push_back(max);
  Method share = method_for(PlannerKind::kGdi);
  share.name = "gdi_share";
  share.gdi_score = GdiScore::kFreeFraction;
  share.description = "GDI, as the text describes (share of positive deviations)";
  out.push_back(share);
  Method clean = share;
  clean.name = "gdi_share_noise_free";
  clean.noise_free = true;
  clean.description = "gdi_share on the rendered depth without the Kinect's noise (the same scenes)";
  out.push_back(clean);
  Method segmented = clean;
  segmented.name = "gdi_share_true_segmentation";
  segmented.true_segmentation = true;
  segmented.description =
      "gdi_share_noise_free with stages 1-4 replaced by the true segmentation (a cluster per visible object, "
      "its pixels' axis)";
  out.push_back(segmented);
  Method segmented_noisy = share;
  segmented_noisy.name = "gdi_share_true_segmentation_noisy";
  segmented_noisy.true_segmentation = true;
  segmented_noisy.description =
      "gdi_share_true_segmentation on the Kinect V1's noisy depth (stage 5 sees the noise, the segmentation does not)";
  out.push_back(segmented_noisy);
  // The failure memory's rows: grasps within 30 mm of a failed one's palm
  // point (about where the 22 mm wide fingers would land again) go last for
  // the next 3 trials ("for a few", issue 10 item 6).
  const FailureMemory memory{3, 0.03};
  Method share_memory = share;
  share_memory.name = "gdi_share_memory";
  share_memory.memory = memory;
  share_memory.description = "gdi_share with a failure memory (" + memory.text() + ")";
  out.push_back(share_memory);
  Method share_capped = share;
  share_capped.name = "gdi_share_failure_cap";
  share_capped.protocol = Protocol::kFailureCap;
  share_capped.description =
      "gdi_share under binpick's first protocol: the top 5 ranked, at most 2 x objects + 2 trials (unless the "
      "experiment says), stopped after the experiment's failures in a row";
  out.push_back(share_capped);
  Method rank1 = share;
  rank1.name = "gdi_share_rank1";
  rank1.top_n = 1;
  rank1.description =
      "gdi_share executing rank 1 only: a plan whose rank 1 fails the checks is not a trial, the next plan sees a "
      "fresh frame";
  out.push_back(rank1);
  Method line = share;
  line.name = "gdi_share_lv_opening";
  line.execution = Execution::kLineLength;
  line.description = "gdi_share opening the fingers to l_v (the planned line in metres at the palm's depth), not the "
                     "full stroke";
  out.push_back(line);
  Method share_oracle_exec = share;
  share_oracle_exec.name = "gdi_share_oracle_execution";
  share_oracle_exec.execution = Execution::kOracle;
  share_oracle_exec.description =
      "gdi_share's grasp executed as the oracle's: opened to the object's true extent about the palm point + the "
      "margin, the pads at the true centre of mass's height (no deeper than GDI found the fingers free)";
  out.push_back(share_oracle_exec);
  Method oracle;
  oracle.name = "oracle";
  oracle.oracle = true;
  oracle.description = "oracle: the true scene's best top-down grasp (the cell's ceiling)";
  out.push_back(oracle);
  Method oracle_memory = oracle;
  oracle_memory.name = "oracle_memory";
  oracle_memory.memory = memory;
  oracle_memory.description = "the oracle with a failure memory (" + memory.text() + ")";
  out.push_back(oracle_memory);
  Method oracle_gdi_exec = oracle;
  oracle_gdi_exec.name = "oracle_gdi_execution";
  oracle_gdi_exec.execution = Execution::kGdi;
  oracle_gdi_exec.description =
      "the oracle's grasp executed as GDI's: the full stroke, the fingertips as deep as they are free up to the "
      "gripper's reach";
  out.push_back(oracle_gdi_exec);
  return out;
}

std::optional<Method> method_from_string(const std::string& name) {
  for (const Method& m : all_methods())
    if (m.name == name) return m;
  return std::nullopt;
}

std::string method_names() {
  std::string s;
  for (const Method& m : all_methods()) s += (s.empty() ? "" : ", ") + m.name;
  return s;
}

}  // namespace binpick::trial
