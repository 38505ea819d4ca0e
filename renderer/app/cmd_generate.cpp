// `pathcast generate orbit|dolly|flyover SCENE -o PATH.yaml [options]`
// (docs/cli.md#generate): a ready-made camera path around a scene, its
// defaults from the scene's box, written as an ordinary commented path of
// look-at keys. The path is checked against the scene (docs/check.md)
// before it is written; defaults that come too close are moved out.
#include <fmt/format.h>

#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <variant>

#include "app/check_gate.h"
#include "app/check_report.h"
#include "app/commands.h"
#include "app/generate_settings.h"
#include "app/run_support.h"
#include "app/version.h"
#include "base/error.h"
#include "base/format.h"
#include "check/path_check.h"
#include "generate/generators.h"
#include "io/diagnostics.h"
#include "io/path_loader.h"
#include "io/scene_loader.h"
#include "path/camera_path.h"
#include "path/rotation_forms.h"
#include "render/embree_scene.h"
#include "scene/geometry.h"

namespace pathcast::app {

namespace {

// Defaults that come too close are moved out by this factor, at most this
// many times (×5.96 in all) before generate gives up.
constexpr double kMoveFactor = 1.25;
constexpr int kMaxMoves = 8;

// The box of everything but the ground planes (generate/framing.h); a
// scene of planes only is framed by its planes.
generate::SceneBox subject_box(const scene::SceneDescription& description,
                               const scene::SceneGeometry& geometry, const std::string& scene_file) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (const bool skip_planes : {true, false}) {
    generate::SceneBox box{glm::dvec3(inf), glm::dvec3(-inf)};
    bool any = false;
    auto skipped = [&](std::size_t object) {
      return skip_planes && std::holds_alternative<scene::PlaneShape>(description.objects[object].shape);
    };
    for (const scene::TriangleMesh& m : geometry.meshes) {
      if (skipped(m.object)) continue;
      for (std::size_t i = 0; i < m.vertex_count(); ++i) {
        box.min = glm::min(box.min, m.vertex(i));
        box.max = glm::max(box.max, m.vertex(i));
        any = true;
      }
    }
    for (const scene::Sphere& s : geometry.spheres) {
      if (skipped(s.object)) continue;
      box.min = glm::min(box.min, s.center - glm::dvec3(s.radius));
      box.max = glm::max(box.max, s.center + glm::dvec3(s.radius));
      any = true;
    }
    if (any) return box;
  }
  throw Error(ExitCode::DataError, SourceMark{scene_file},
              "the scene has no geometry for generate to frame (objects: none that build any surface)");
}

generate::GeneratedPath make_path(const GeneratePlan& plan) {
  switch (plan.kind) {
    case GenerateKind::Orbit:
      return generate::make_orbit(plan.orbit, plan.timing);
    case GenerateKind::Dolly:
      return generate::make_dolly(plan.dolly, plan.timing);
    case GenerateKind::Flyover:
      return generate::make_flyover(plan.flyover, plan.timing);
  }
  return {};
}

// A key the user placed may look straight up or down, or sit on its target.
void check_keys(const generate::GeneratedPath& g, GenerateKind kind) {
  for (const generate::LookAtKey& k : g.keys) {
    const auto look = path::quat_look_at(k.position, k.target, {0.0, 1.0, 0.0}, 0.0);
    if (look.status == path::LookAtStatus::Ok) continue;
    throw_usage_error(fmt::format(
        "the {} has a camera at {} that {} its target {}: move --target{}", to_string(kind),
        shortest(k.position),
        look.status == path::LookAtStatus::TargetAtPosition ? "sits on" : "looks straight up or down at",
        shortest(k.target), kind == GenerateKind::Dolly ? ", --from or --to" : ", --radius or --height"));
  }
}

// The command line, for the file's header: the values as typed, the
// options in --help's order (CLI11 keeps no other).
std::string command_line(const GenerateCliOptions& o) {
  std::string line = "pathcast generate";
  for (const CLI::Option* opt : o.cli->get_options()) {
    if (opt->count() == 0) continue;
    const bool positional = opt->get_lnames().empty() && opt->get_snames().empty();
    if (!positional)  // the short name when there is one
      line += " " + (opt->get_snames().empty() ? "--" + opt->get_lnames()[0] : "-" + opt->get_snames()[0]);
    for (const std::string& r : opt->results()) line += " " + r;
  }
  return line;
}

std::string nearest_text(const check::CheckReport& r) {
  if (!r.collisions.empty())
    return fmt::format("goes through '{}' at t={:.3f} s", r.collisions.front().object.name,
                       r.collisions.front().t);
  return fmt::format("comes within {:.4g} of '{}' at t={:.3f} s", r.min_clearance.distance,
                     r.min_clearance.object.name, r.min_clearance.t);
}

std::vector<std::string> header_notes(const GenerateCliOptions& o, const GeneratePlan& plan,
                                      const generate::GeneratedPath& g, double clearance,
                                      double min_distance) {
  std::vector<std::string> n = {fmt::format("{} of {}, generated by pathcast {}:", to_string(plan.kind),
                                            o.scene, PATHCAST_VERSION_STRING),
                                "  " + command_line(o), "", plan.what + "."};
  switch (plan.kind) {
    case GenerateKind::Orbit:
      n.push_back(fmt::format("{} keys evenly spaced in angle ({} apart), {} turn{} in {} s{}.",
                              g.keys.size(),
                              generate::degrees_note(2.0 * std::numbers::pi * plan.orbit.turns /
                                                     (g.loop ? g.keys.size() : g.keys.size() - 1)),
                              shortest(plan.orbit.turns), plan.orbit.turns == 1.0 ? "" : "s",
                              shortest(plan.timing.duration), g.loop ? ", a closed loop" : ", an open arc"));
      n.push_back("Each key's handles are those of the best cubic arc of the circle, and constant-speed");
      n.push_back("timing keeps the speed constant: the camera circles at one angular rate. Edit a key");
      n.push_back("and its handles no longer fit: delete them to let Bezier choose its own tangents.");
      break;
    case GenerateKind::Dolly:
      n.push_back(
          fmt::format("A straight move in {} s with {} keys, easing in and out; every key looks at the",
                      shortest(plan.timing.duration), g.keys.size()));
      n.push_back("same target. Add a key between them, or move one, to bend the move.");
      break;
    case GenerateKind::Flyover:
      n.push_back(
          fmt::format("Straight passes joined by half-circle turns (handles: quarter-circle arcs), {} s,",
                      shortest(plan.timing.duration)));
      n.push_back(
          fmt::format("looking ahead and {}° down; easing in and out.", shortest(plan.flyover.pitch_deg)));
      break;
  }
  n.push_back(fmt::format("Checked against the scene: no collision, at least {:.4g} units from every surface",
                          min_distance));
  n.push_back(fmt::format("(clearance {:.4g}; pathcast check {} {}{}).", clearance, o.scene, o.output,
                          o.given("--clearance") ? " --clearance " + shortest(o.clearance) : ""));
  n.push_back("");
  return n;
}

int run_generate(const GenerateCliOptions& o) {
  // 1. The command line alone (64).
  const GenerateKind kind = validate_generate_options(o);

  // 2. The scene (65, 66), its box and its Embree scene, built once.
  io::Diagnostics diagnostics;
  const scene::SceneDescription description = io::load_scene(o.scene, diagnostics);
  diagnostics.print(stderr);
  const scene::SceneGeometry geometry = scene::build_geometry(description);
  const generate::SceneBox box = subject_box(description, geometry, o.scene);
  const render::EmbreeScene scene(geometry, description.sky, description.sun);
  const double clearance = o.given("--clearance") ? o.clearance : check::default_clearance(scene);
  const double aspect = static_cast<double>(description.render.width) / description.render.height;

  // 3. Generate and check; move defaults out while the path is not clear.
  double scale = 1.0;
  std::string first_miss;
  for (int move = 0;; ++move) {
    const GeneratePlan plan = plan_generate(o, kind, box, aspect, clearance, scale);
    generate::GeneratedPath g = make_path(plan);
    check_keys(g, kind);
    const path::CameraPath camera(generate::to_path_spec(g));
    check::CheckOptions options;
    options.clearance = clearance;
    options.fps = camera.fps();
    const check::CheckReport report = check::check_path(scene, camera, options);
    if (!report.passed()) {
      if (!plan.movable || move == kMaxMoves) {
        print_check_table(stderr, report, o.scene + " x generated " + std::string(to_string(kind)));
        std::fprintf(stderr,
                     "pathcast: the %s (%s) %s, closer than the clearance %.4g%s; give %s or a smaller "
                     "--clearance; nothing written\n",
                     to_string(kind), plan.what.c_str(), nearest_text(report).c_str(), clearance,
                     plan.movable ? fmt::format(" even moved out x{:.3g}", scale).c_str() : "",
                     kind == GenerateKind::Orbit   ? "a larger --radius or --height"
                     : kind == GenerateKind::Dolly ? "other --from, --to or --target"
                                                   : "a larger --height");
        return kCheckFailed;
      }
      if (move == 0) first_miss = nearest_text(report);
      scale *= kMoveFactor;
      continue;
    }
    if (move > 0)  // say once what was moved, and why
      std::fprintf(
          stderr,
          "pathcast: the %s with its defaults %s, closer than the clearance %.4g%s: moved it out x%.3g: %s\n",
          to_string(kind), first_miss.c_str(), clearance,
          o.given("--clearance")
              ? ""
              : " (1% of the scene's diagonal, ground planes included; --clearance D allows a closer path)",
          scale, plan.what.c_str());

    // 4. Write what loads back as a path (a failure here is a bug).
    g.notes = header_notes(o, plan, g, clearance, report.min_clearance.distance);
    write_path_file(o.output, generate::write_generated_yaml(g), "the generated path");
    std::fprintf(
        stderr,
        "pathcast: wrote %s: %s %s, %zu keys, %s s at %s fps (%d frames), clear by %.4g (clearance %.4g)\n",
        o.output.c_str(), to_string(kind), plan.what.c_str(), g.keys.size(),
        shortest(plan.timing.duration).c_str(), shortest(plan.timing.fps).c_str(), camera.frame_count(),
        report.min_clearance.distance, clearance);
    return 0;
  }
}

void define_generate(CLI::App* sub, GenerateCliOptions& o) {
  o.cli = sub;
  sub->add_option("KIND", o.kind, "orbit, dolly or flyover")->required();
  add_scene_argument(*sub, o.scene);
  sub->add_option("-o,--output", o.output, "the camera path to write (YAML)")->required();
  sub->add_option("--duration", o.duration, "seconds the path lasts (default: 10)");
  sub->add_option("--fps", o.fps, "frames per second of the path (default: 30)");
  sub->add_option("--fov", o.fov, "vertical field of view in degrees (default: 50); also sets the framing");
  sub->add_option(
      "--keys", o.keys,
      "orbit: keys per turn (default: 36); dolly: keys along the move (default: 2); flyover: keys "
      "along each pass (default: 2)");
  sub->add_option(
      "--clearance", o.clearance,
      "the distance the camera must keep from every surface (default: pathcast check's, 1% of the "
      "scene's bounding-box diagonal)");
  sub->add_option("--radius", o.radius,
                  "orbit: horizontal distance from the target (default: the whole scene in view)");
  sub->add_option(
      "--height", o.height,
      "orbit, flyover: the camera's height above the ground, the scene's lowest point without its "
      "ground planes (default: orbit 25 degrees above the target; flyover above the top by 0.3 of "
      "the scene's longer side)");
  sub->add_option("--turns", o.turns, "orbit: number of turns; a whole number closes the loop (default: 1)");
  sub->add_option("--target", o.target,
                  "orbit, dolly: the point X,Y,Z looked at (default: the centre of the scene's box)");
  sub->add_option("--from", o.from,
                  "dolly: where the move starts, X,Y,Z (default: the whole scene in view, "
                  "from the +Z side, 15 degrees above the target)");
  sub->add_option("--to", o.to,
                  "dolly: where the move ends, X,Y,Z (default: half way from --from to the target)");
  sub->add_option(
      "--passes", o.passes,
      "flyover: straight passes over the scene along its longer side, joined by turns (default: 1)");
  sub->footer(
      "The scene's box leaves out its ground planes. The path is checked as `pathcast check` does, with\n"
      "the same default clearance; defaults that come too close are moved out (x1.25, at most 8 times),\n"
      "and values given are never changed: a path that is still not clear is exit 1, nothing written.\n"
      "See docs/cli.md#generate.\n"
      "\n"
      "Examples:\n"
      "  pathcast generate orbit scenes/atrium.yaml -o orbit.yaml\n"
      "  pathcast render scenes/atrium.yaml orbit.yaml -o out/orbit/frame_####.png --video out/orbit.mp4\n"
      "  pathcast generate dolly scenes/primitives.yaml -o dolly.yaml --duration 6\n"
      "  pathcast generate flyover scenes/atrium.yaml -o flyover.yaml --passes 3\n"
      "\n"
      "Exit status: 0 written, 1 the path is not clear of the scene (nothing written), 64 bad command\n"
      "line, 65 bad scene data, 66 scene file missing, 73 output cannot be written.\n");
}

}  // namespace

const DefineCommand kDefineGenerate = define_command<GenerateCliOptions, define_generate, run_generate>;

}  // namespace pathcast::app
