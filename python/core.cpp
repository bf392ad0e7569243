// granudamp._core: the application services (app/service/) for Python
// (python/granudamp/__init__.py wraps it). Documents cross as JSON text, so no converter is
// needed and every call but the error translation runs without the GIL: a simulation, a study
// or a render never holds up the interpreter's other threads.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "case_loader.hpp"
#include "case_schema.hpp"
#include "output_directory.hpp"
#include "png_io.hpp"
#include "run_service.hpp"
#include "simulation_error.hpp"
#include "study_plan.hpp"
#include "study_service.hpp"
#include "prediction_service.hpp"
#include "trajectory_file.hpp"
#include "trajectory_renderer.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;
using nlohmann::json;

namespace granudamp {
namespace {

// A document given as a dict (its text) or read from a file, with --set style overrides.
json caseDocument(const std::string& text, const std::string& path,
                  const std::vector<std::string>& overrides, const std::string& source) {
  json document = text.empty() ? readJsonFile(path) : json::parse(text);
  for (const std::string& o : overrides) applyOverride(document, o, source);
  return document;
}

// {"resolved": the case with its defaults, "derived": alpha, restitution, contact time...}.
std::string resolve(const std::string& text, const std::string& path,
                    const std::vector<std::string>& overrides, const std::string& source) {
  const LoadedCase loaded = resolveCase(caseDocument(text, path, overrides, source), source);
  return json{{"resolved", loaded.resolved}, {"derived", derivedToJson(loaded.derived)}}.dump();
}

// result.json's content; with out, written there as `granudamp run` writes it.
std::string run(const std::string& text, const std::string& path,
                const std::vector<std::string>& overrides, const std::string& source,
                const std::string& out, int threads) {
  LoadedCase loaded = resolveCase(caseDocument(text, path, overrides, source), source);
  loaded.scene.threads = std::max(1, threads);
  if (!out.empty()) prepareOutputDirectory(out);
  return runCaseInto(loaded, out).json.dump();
}

// report.json's content, as the study into out wrote it (its cache: a rerun resumes).
std::string study(const std::string& text, const std::string& path,
                  const std::vector<std::string>& overrides, const std::string& source,
                  const std::string& out, int jobs) {
  const std::string directory = path.empty() ? fs::current_path().string()
                                             : fs::path(path).parent_path().string();
  const json document = text.empty() ? readJsonFile(path) : json::parse(text);
  const StudyPlan plan = resolveStudy(document, source, directory, overrides);
  prepareOutputDirectory(out);
  StudyOptions options;
  options.outDir = out;
  options.jobs = std::max(1, jobs);
  return runStudyInto(plan, fs::path(source).stem().string(), options, curveStyles({plan}))
      .report.dump();
}

// report.json's content of `granudamp predict`.
std::string predict(const std::string& characterization, const std::string& structure,
                    const std::vector<std::string>& overrides, const std::string& out,
                    const std::string& compare) {
  return predictInto(characterization, structure, overrides, out, compare).report.dump();
}

RenderSettings renderSettings(const std::string& view, int width, int height) {
  RenderSettings settings;
  const std::vector<std::string> views = choiceNames(kViews);
  if (std::find(views.begin(), views.end(), view) == views.end()) {
    throw CaseError({"view: must be perspective, side or top, got \"" + view + "\""});
  }
  settings.view = valueNamed(kViews, view);
  if (width < 16 || height < 16) throw CaseError({"width, height: at least 16 pixels"});
  settings.width = width;
  settings.height = height;
  return settings;
}

// The frames of runDir written into out: frames.json's content (each frame's file and time).
std::string renderFiles(const std::string& runDir, const std::string& out,
                        const std::string& view, int width, int height) {
  const RenderSettings settings = renderSettings(view, width, height);
  readTrajectory(runDir, false);  // the index is sound before anything is written
  prepareOutputDirectory(out);
  renderTrajectory(runDir, out, settings);
  return readJsonFile((fs::path(out) / "frames.json").string()).dump();
}

// A PNG as (height, width, 3) bytes, row 0 at the top.
py::tuple readRgb(const std::string& path) {
  Image image;
  {
    const py::gil_scoped_release release;
    image = readPng(path);
  }
  std::string rgb(static_cast<std::size_t>(image.width) * image.height * 3, '\0');
  for (std::size_t p = 0; p < rgb.size() / 3; ++p) {
    for (int c = 0; c < 3; ++c) rgb[3 * p + c] = static_cast<char>(image.rgba[4 * p + c]);
  }
  return py::make_tuple(image.height, image.width, py::bytes(rgb));
}

}  // namespace
}  // namespace granudamp

PYBIND11_MODULE(_core, m) {
  using namespace granudamp;
  m.doc() = "granudamp's engine, studies and renderer (use the granudamp package)";
  // Bad input (a case, a study, a trajectory, a directory): CaseError, a ValueError, with
  // the CLI's message; an unstable run: SimulationError, with its diagnosis.
  static py::exception<CaseError> caseError(m, "CaseError", PyExc_ValueError);
  static py::exception<SimulationError> simulationError(m, "SimulationError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const CaseError& e) {
      caseError(e.what());
    } catch (const TrajectoryError& e) {
      caseError(e.what());
    } catch (const BadInput& e) {
      caseError(e.what());
    } catch (const json::parse_error& e) {
      caseError(e.what());
    } catch (const SimulationError& e) {
      simulationError(e.what());
    }
  });
  const auto released = py::call_guard<py::gil_scoped_release>();
  m.def("resolve", &resolve, released);
  m.def("run", &run, released);
  m.def("study", &study, released);
  m.def("predict", &predict, released);
  m.def("render_files", &renderFiles, released);
  m.def("read_rgb", &readRgb);
  m.attr("cases_directory") = GRANUDAMP_CASES_DIR;
}
