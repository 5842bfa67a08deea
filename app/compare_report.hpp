#pragma once
// The words `skinview compare` prints: what each check compares and its
// tolerance (once), one line per frame with its figures, and for a failing
// check a sentence naming the frame's first vertex or pixel at fault, the
// value got and the value wanted. Only formatting: the verdict is the
// engine's (engine/render/skinning_check.hpp).
#include <string>
#include <vector>

#include "engine/render/skinning_check.hpp"
#include "engine/vsskin/output_check.hpp"

namespace skinview::app {

// The lines naming every check of `check` and its tolerance, for a model
// whose triangle count is `triangles`.
std::vector<std::string> describeChecks(const render::SkinningCheck& check);

// The figures of one frame after "frame N t=T s: " (no trailing newline).
std::string frameFigures(const render::FrameVerdict& verdict, double diagonal);

// One sentence per failing check of a frame, each starting with its name
// ("positions: vertex 12 is skinned to ...").
std::vector<std::string> frameFailures(const render::FrameVerdict& verdict, const render::SkinningCheck& check);

// The sentence for a failing triangles check (once per model).
std::string trianglesFailure(const vsskin::Finding& triangles);

// The names of the checks that failed in `verdict` ("positions", "oD0", "picture").
std::vector<std::string> failedChecks(const render::FrameVerdict& verdict);

}  // namespace skinview::app
