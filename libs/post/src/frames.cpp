// SPDX-License-Identifier: Apache-2.0
#include "scree/post/frames.h"

#include <filesystem>
#include <optional>
#include <vector>

#include "scree/core/error.h"
#include "scree/io/loads.h"
#include "scree/post/symmetry_unfold.h"

namespace scree::post {

void forEachFrame(const std::string& folder,
                  const std::function<void(const std::string&, const io::Frame&)>& visit,
                  const Progress& progress) {
  const std::vector<std::string> files = io::listFrames(folder);
  if (files.empty()) throw IoError(folder, "the folder holds no frame files (frame_NNNNN.h5)");
  std::string first_hash, first_name, first_file;
  double last_time = 0;
  std::string last_file;
  for (std::size_t k = 0; k < files.size(); ++k) {
    io::Frame frame = io::readFrame(files[k]);
    unfoldSymmetry(frame.params, frame.particles);  // a run of one side: the whole scene
    if (k == 0) {
      first_hash = frame.params.case_hash;
      first_name = frame.params.case_name;
      first_file = files[k];
    } else {
      // Metrics over frames of two runs would be meaningless; a stale frame left in the
      // folder by an earlier run is the usual cause.
      if (frame.params.case_hash != first_hash)
        throw Error("frames from different cases: " + first_file + " (case '" + first_name +
                    "', hash " + first_hash + ") and " + files[k] + " (case '" +
                    frame.params.case_name + "', hash " + frame.params.case_hash +
                    "); remove the stale frames or point at the folder of one run");
      if (frame.info.time < last_time)
        throw Error("frame times run backwards: " + last_file +
                    " (t = " + std::to_string(last_time) + " s) then " + files[k] +
                    " (t = " + std::to_string(frame.info.time) + " s)");
    }
    last_time = frame.info.time;
    last_file = files[k];
    visit(files[k], frame);
    if (progress) progress(k + 1, files.size());
  }
}

ColumnCollapseResult analyseColumnCollapse(const std::string& folder, const Progress& progress,
                                           double rest_hold) {
  ColumnCollapseAnalysis analysis;
  analysis.setRestHold(rest_hold);
  forEachFrame(
      folder,
      [&](const std::string& path, const io::Frame& frame) {
        analysis.addFrame(frame.info.time, frame.params, frame.particles, path);
      },
      progress);
  return analysis.finish();
}

SceneChoice chooseSceneOf(const std::string& folder, bool post_file_given) {
  const std::vector<std::string> files = io::listFrames(folder);
  if (files.empty()) throw IoError(folder, "the folder holds no frame files (frame_NNNNN.h5)");
  const io::Frame first = io::readFrame(files.front());
  return chooseScene(first.params, post_file_given);
}

ReportKind detectScene(const std::string& folder) { return chooseSceneOf(folder).kind; }

GenericResult analyseGeneric(const std::string& folder, const std::string& scene_reason,
                             const Progress& progress, double rest_hold) {
  GenericAnalysis analysis;
  analysis.setRestHold(rest_hold);
  forEachFrame(
      folder,
      [&](const std::string& path, const io::Frame& frame) {
        analysis.addFrame(frame.info.time, frame.params, frame.particles, path);
      },
      progress);
  return analysis.finish(scene_reason);
}

SlopeFlowResult analyseSlopeFlow(const std::string& folder, const std::string& post_file,
                                 const Progress& progress, const std::string& scene_file,
                                 const std::vector<double>& view_times, double rest_hold) {
  std::optional<SlopeFlowAnalysis> analysis;
  const std::size_t frames_total = io::listFrames(folder).size();
  forEachFrame(
      folder,
      [&](const std::string& path, const io::Frame& frame) {
        // The setup needs the run parameters (gravity, walls, domain): the first frame's.
        if (!analysis) {
          analysis.emplace(readSlopeSetup(frame.params, post_file));
          analysis->setViews(view_times, frames_total);
          // The wall loads sphrun writes beside the frames: the peaks between frames.
          const std::string loads = (std::filesystem::path(folder) / io::kLoadsCsv).string();
          std::error_code ec;
          if (std::filesystem::is_regular_file(loads, ec)) {
            io::LoadSeries series = io::readLoadSeries(loads);
            unfoldSymmetry(frame.params, series);
            analysis->setLoads(std::move(series), loads);
          }
          analysis->setRestHold(rest_hold);
          if (!scene_file.empty()) {
            io::Scene scene = io::readScene(scene_file);
            if (scene.params.case_hash != frame.params.case_hash)
              throw Error("the scene file " + scene_file + " (case '" + scene.params.case_name +
                          "', hash " + scene.params.case_hash + ") is not of the frames' case (" +
                          path + ": case '" + frame.params.case_name + "', hash " +
                          frame.params.case_hash + "); pass the run's own scene.h5");
            unfoldSymmetry(scene.params, scene.particles);
            analysis->setWallNormals(scene.particles, scene_file);
          }
        }
        analysis->addFrame(frame.info.time, frame.params, frame.particles, path);
      },
      progress);
  return analysis->finish();
}

}  // namespace scree::post
