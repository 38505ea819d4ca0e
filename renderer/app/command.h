// A subcommand: its CLI11 definition and what runs once the line is parsed.
// Each subcommand lives in its own file (app/cmd_*.cpp); commands.cpp makes
// them all from one table. The real work happens in the modules below (io,
// render, path).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>

namespace pathcast::app {

struct Command {
  CLI::App* cli = nullptr;
  std::function<int()> run;  // returns the exit status; may throw pathcast::Error
};

// What a subcommand's file provides: adds its arguments, options and footer
// to the CLI11 subcommand made for it, and returns what runs once it is
// parsed.
using DefineCommand = std::function<int()> (*)(CLI::App* sub);

// A row of the table in commands.cpp: a subcommand's name, its line in
// `pathcast --help`, and its file's DefineCommand.
struct Subcommand {
  const char* name;
  const char* description;
  DefineCommand define;
};

// The usual DefineCommand: one Options object, filled by CLI11 while parsing
// (`add`) and read by `run` afterwards, so both share it.
template <class Options, void (*add)(CLI::App*, Options&), int (*run)(const Options&)>
std::function<int()> define_command(CLI::App* sub) {
  auto options = std::make_shared<Options>();
  add(sub, *options);
  return [options] { return run(*options); };
}

// The positional arguments most commands take, with the same help everywhere.
void add_scene_argument(CLI::App& sub, std::string& scene);
void add_path_argument(CLI::App& sub, std::string& path,
                       const char* help = "camera path file (YAML; see paths/*.yaml)");
// SCENE PATH, as render, compare and check take them.
void add_scene_and_path_arguments(CLI::App& sub, std::string& scene, std::string& path);

}  // namespace pathcast::app
