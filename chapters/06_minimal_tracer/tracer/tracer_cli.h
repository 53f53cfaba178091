#pragma once
// tracer_cli.h: the course tracer's command line (tracer --help), as a function, so that the
// chapter that links the `tracer` executable can add the kinds of object it knows.
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "06_minimal_tracer/tracer/scene.h"
#include "06_minimal_tracer/tracer/scene_search.h"

namespace rt {

// The searches `--accel NAME` may choose besides "list" (every object in turn): chapter 09
// adds "bvh". Each makes its search for one scene, which outlives it, with the filters
// (filters.h) or without (--no-filters).
using SceneSearchMaker =
    std::function<std::unique_ptr<SceneSearch>(const Scene& scene, bool filters)>;
using SceneSearches = std::map<std::string, SceneSearchMaker>;

// Runs `tracer` with argv; JSON scenes may use the kinds in `more` besides sphere, plane,
// triangle and mesh, meshes from the sources in `meshes` and --accel the searches in
// `searches`. Returns the exit code
// (rt::run_main's).
int tracer_main(int argc, char** argv, const ObjectKinds& more, const MeshSources& meshes,
                const SceneSearches& searches);

}  // namespace rt
