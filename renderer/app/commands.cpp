#include "app/commands.h"

namespace pathcast::app {

namespace {

// Every subcommand, in the order of `pathcast --help`: its name, its line
// in that help, and its file's DefineCommand.
const Subcommand kCommands[] = {
    {"demo", "Render the built-in atrium flythrough: PNG frames and an MP4 video, no input files needed",
     kDefineDemo},
    {"render", "Render the frames of a camera path through a scene (EXR/PNG, video)", kDefineRender},
    {"sample", "Print the interpolated camera pose along a camera path, one row per frame (CSV or JSON)",
     kDefineSample},
    {"metrics", "Smoothness metrics of a camera path, per interpolation method", kDefineMetrics},
    {"compare", "Render a path with several orientation methods side by side (video, plots, metrics)",
     kDefineCompare},
    {"batch", "Render many scene x path jobs from a jobs file: each scene built once, resumable, shardable",
     kDefineBatch},
    {"check", "Check a camera path against a scene: collisions with surfaces and clearance along the path",
     kDefineCheck},
    {"retime", "New key times for a path: the shortest that keep given speed and acceleration limits",
     kDefineRetime},
    {"generate", "Write a ready-made camera path around a scene: an orbit, a dolly or a flyover",
     kDefineGenerate},
    {"smooth",
     "A smooth path from a dense, jittery camera track, within a distance and an angle of every key",
     kDefineSmooth},
    {"info", "Build a scene and print its triangles, bounds, BVH build time and memory", kDefineInfo},
    {"import", "Write a pathcast camera path from a glTF camera animation or a nerfstudio camera path",
     kDefineImport},
    {"export", "Bake a camera path into a glTF animated camera or a nerfstudio camera path", kDefineExport},
};

}  // namespace

void register_commands(CLI::App& cli, std::vector<Command>& out) {
  for (const Subcommand& command : kCommands) {
    CLI::App* sub = cli.add_subcommand(command.name, command.description);
    out.push_back({sub, command.define(sub)});
  }
}

void add_scene_argument(CLI::App& sub, std::string& scene) {
  sub.add_option("SCENE", scene, "scene file (YAML; see scenes/*.yaml)")->required();
}

void add_path_argument(CLI::App& sub, std::string& path, const char* help) {
  sub.add_option("PATH", path, help)->required();
}

void add_scene_and_path_arguments(CLI::App& sub, std::string& scene, std::string& path) {
  add_scene_argument(sub, scene);
  add_path_argument(sub, path);
}

}  // namespace pathcast::app
