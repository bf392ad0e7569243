#include "bench_ladders.hpp"

// The ladders' rungs: what each changes from the reference (docs/benchmarks.md gives the
// reasons for each choice).
namespace granudamp {

using nlohmann::json;

namespace {

constexpr const char* kStiffnessScale = "contact.stiffness_scale";

BenchRung rung(std::string group, std::string label, json set, std::string preset = "",
               bool reference = false) {
  return {std::move(group), std::move(label), std::move(set), std::move(preset), reference};
}

}  // namespace

const std::vector<BenchRung>& sceneRungs() {
  // The reference resolves each contact with 100 steps. The time-step rungs change the step;
  // the softer-contact rungs the stiffness and the step (the point of softer springs); the
  // others one thing from the paper preset's 50 steps per contact.
  static const std::vector<BenchRung> rungs = [] {
    std::vector<BenchRung> r;
    r.push_back(rung("reference", "100 steps/contact", {{"time.steps_per_contact", 100}}, "", true));
    for (const int spc : {50, 35, 25, 16, 12, 10, 8}) {
      r.push_back(rung("time step", std::to_string(spc) + " steps/contact",
                   {{"time.steps_per_contact", spc}},
                   spc == 50 ? "paper" : spc == 8 ? "preview" : ""));
    }
    for (const double scale : {0.3, 0.1, 0.03}) {
      char label[64];
      std::snprintf(label, sizeof label, "stiffness x %g, 25 steps/contact", scale);
      r.push_back(rung("softer contacts", label,
                   {{kStiffnessScale, scale}, {"time.steps_per_contact", 25}}));
    }
    r.push_back(rung("softer contacts", "stiffness x 0.1, 12 steps/contact",
                 {{kStiffnessScale, 0.1}, {"time.steps_per_contact", 12}}));
    r.push_back(rung("softer contacts", "stiffness / 3, 8 steps/contact",
                 {{kStiffnessScale, 1.0 / 3.0}, {"time.steps_per_contact", 8}}));
    const json paper = {{"time.steps_per_contact", 50}};
    const auto withPaper = [&](json set) {
      set.update(paper);
      return set;
    };
    r.push_back(rung("model terms", "no rotation", withPaper({{"contact.rotation", false}})));
    r.push_back(rung("model terms", "sliding law (eq. 9)", withPaper({{"contact.tangential", "sliding"}})));
    r.push_back(rung("model terms", "frictionless", withPaper({{"contact.friction", 0.0}})));
    r.push_back(rung("model terms", "no normal damping (e = 1)", withPaper({{"contact.alpha", 0.0}})));
    r.push_back(rung("precision", "single-precision contact law",
                 withPaper({{"contact.precision", "single"}})));
    for (const double skin : {0.05, 0.5, 1.0}) {
      char label[48];
      std::snprintf(label, sizeof label, "skin %g r", skin);
      r.push_back(rung("neighbour skin", label, withPaper({{"neighbor.skin_ratio", skin}})));
    }
    return r;
  }();
  return rungs;
}

const std::vector<BenchRung>& responseRungs() {
  // Every rung runs under the study file's own criterion (its steady_state: a precision fine
  // enough to tell the rungs apart), so that only the model changes: the time step, the
  // contacts' stiffness (the step following the contact time), the law's precision, one
  // start instead of two; and last the preview preset as it stands.
  static const std::vector<BenchRung> rungs = [] {
    std::vector<BenchRung> r;
    const auto withPaper = [](json set) {
      set["fidelity"] = "paper";
      return set;
    };
    r.push_back(rung("reference", "50 steps/contact (paper)",
                     withPaper({{"time.steps_per_contact", 50}}), "paper", true));
    for (const int spc : {24, 16, 12, 8}) {
      r.push_back(rung("time step", std::to_string(spc) + " steps/contact",
                       withPaper({{"time.steps_per_contact", spc}}), spc == 8 ? "preview" : ""));
    }
    for (const double scale : {1.0 / 3.0, 0.1, 1.0 / 30.0}) {
      char label[64];
      std::snprintf(label, sizeof label, "stiffness / %.0f, 12 steps/contact", 1.0 / scale);
      r.push_back(rung("softer contacts", label,
                       withPaper({{kStiffnessScale, scale}, {"time.steps_per_contact", 12}})));
    }
    // The cheapest step and stiffness that kept within 3% (docs/benchmarks.md), together, and
    // with the law in single precision or one start.
    r.push_back(rung("softer contacts", "stiffness / 3, 8 steps/contact",
                     withPaper({{kStiffnessScale, 1.0 / 3.0}, {"time.steps_per_contact", 8}})));
    r.push_back(rung("precision", "single-precision law, 8 steps/contact",
                     withPaper({{"contact.precision", "single"}, {"time.steps_per_contact", 8}})));
    r.push_back(rung("starts", "one start, 8 steps/contact",
                     withPaper({{"steady_state.starts", 1}, {"time.steps_per_contact", 8}})));
    r.push_back(rung("preset", "preview", {{"fidelity", "preview"}}, "preview"));
    return r;
  }();
  return rungs;
}

}  // namespace granudamp
