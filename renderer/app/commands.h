// Every subcommand, one per file (app/cmd_*.cpp) that defines its
// kDefineNAME; register_commands makes them from the table in commands.cpp.
#pragma once

#include <vector>

#include "app/command.h"

namespace pathcast::app {

// Adds every subcommand to `cli`, in the order of the help.
void register_commands(CLI::App& cli, std::vector<Command>& out);

extern const DefineCommand kDefineSample;
extern const DefineCommand kDefineMetrics;
extern const DefineCommand kDefineRender;
extern const DefineCommand kDefineInfo;
extern const DefineCommand kDefineDemo;
extern const DefineCommand kDefineCompare;
extern const DefineCommand kDefineBatch;
extern const DefineCommand kDefineImport;
extern const DefineCommand kDefineExport;
extern const DefineCommand kDefineCheck;
extern const DefineCommand kDefineRetime;
extern const DefineCommand kDefineGenerate;
extern const DefineCommand kDefineSmooth;

}  // namespace pathcast::app
