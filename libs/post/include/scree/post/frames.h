// SPDX-License-Identifier: Apache-2.0
#pragma once
// Reading a frames folder for the metrics: every frame in order, checked to come from one case.
#include <cstddef>
#include <functional>
#include <string>

#include "scree/io/files.h"
#include "scree/post/column_collapse.h"

namespace scree::post {

// Called after each frame with (frames done, frames in the folder).
using Progress = std::function<void(std::size_t, std::size_t)>;

// Calls `visit(path, frame)` for each frame_NNNNN.h5 of `folder` in index order. Throws
// IoError for a missing or empty folder, FormatError for an unreadable or truncated frame, and
// Error naming both files when two frames carry different case hashes or time runs backwards.
void forEachFrame(const std::string& folder,
                  const std::function<void(const std::string&, const io::Frame&)>& visit,
                  const Progress& progress = {});

// The column collapse metrics of a frames folder.
ColumnCollapseResult analyseColumnCollapse(const std::string& folder,
                                           const Progress& progress = {});

}  // namespace scree::post
