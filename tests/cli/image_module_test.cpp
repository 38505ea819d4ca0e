// The image module (docs/architecture.md#the-image-module): the pathcast
// binary does not link OpenImageIO; it loads pathcast_oiio.so only in the
// commands and scenes that read an image or sample a texture, and says in
// one line, exit 70 and before any output, when the module cannot be loaded.
#include <elf.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "run_pathcast.h"

extern char** environ;

namespace pathcast::testing {
namespace {

namespace fs = std::filesystem;

const std::string kTextured = (kSource / "scenes" / "textured.yaml").string();
const std::string kAtriumPath = (kSource / "paths" / "atrium.yaml").string();

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The DT_NEEDED names of a 64-bit ELF file, read from its dynamic section.
std::vector<std::string> needed_libraries(const fs::path& file) {
  const std::string b = slurp(file);
  std::vector<std::string> out;
  if (b.size() < sizeof(Elf64_Ehdr) || b.compare(0, 4, ELFMAG) != 0 || b[EI_CLASS] != ELFCLASS64) {
    ADD_FAILURE() << file << " is not a 64-bit ELF file";
    return out;
  }
  Elf64_Ehdr eh;
  std::memcpy(&eh, b.data(), sizeof eh);
  std::vector<Elf64_Shdr> sections(eh.e_shnum);
  for (int i = 0; i < eh.e_shnum; ++i)
    std::memcpy(&sections[i], b.data() + eh.e_shoff + i * sizeof(Elf64_Shdr), sizeof(Elf64_Shdr));
  for (const Elf64_Shdr& s : sections) {
    if (s.sh_type != SHT_DYNAMIC) continue;
    const Elf64_Shdr& strings = sections.at(s.sh_link);
    for (std::size_t off = 0; off + sizeof(Elf64_Dyn) <= s.sh_size; off += sizeof(Elf64_Dyn)) {
      Elf64_Dyn d;
      std::memcpy(&d, b.data() + s.sh_offset + off, sizeof d);
      if (d.d_tag == DT_NULL) break;
      if (d.d_tag == DT_NEEDED) out.emplace_back(b.data() + strings.sh_offset + d.d_un.d_val);
    }
  }
  return out;
}

bool any_contains(const std::vector<std::string>& names, const std::string& part) {
  for (const std::string& n : names)
    if (n.find(part) != std::string::npos) return true;
  return false;
}

std::string command_output(const std::string& command) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  if (p == nullptr) return out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  ::pclose(p);
  return out;
}

// Runs `exe` with `args` in this environment changed by `env` (an empty
// value removes the variable).
RunResult run_with(const fs::path& exe, const std::vector<std::string>& args,
                   const std::map<std::string, std::string>& env) {
  std::vector<std::string> text;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    if (!env.count(entry.substr(0, entry.find('=')))) text.push_back(entry);
  }
  for (const auto& [name, value] : env)
    if (!value.empty()) text.push_back(name + "=" + value);
  std::vector<char*> envp;
  for (std::string& t : text) envp.push_back(t.data());
  envp.push_back(nullptr);
  std::vector<std::string> argv_text{exe.string()};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);

  const fs::path dir = scratch_dir();
  const fs::path out = dir / "module_out.txt", err = dir / "module_err.txt";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  RunResult r;
  if (::posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data()) == 0) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  posix_spawn_file_actions_destroy(&actions);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

fs::path exe() { return std::getenv("PATHCAST_EXE"); }

// The shared objects the dynamic loader opened, as LD_DEBUG=files reports them.
RunResult run_tracing_loads(const std::vector<std::string>& args) {
  return run_with(exe(), args, {{"LD_DEBUG", "files"}, {"PATHCAST_IMAGE_MODULE", ""}});
}

TEST(ImageModule, TheBinaryDoesNotLinkOpenImageIO) {
  const std::vector<std::string> needed = needed_libraries(exe());
  ASSERT_FALSE(needed.empty()) << "no DT_NEEDED entries read from " << exe();
  EXPECT_FALSE(any_contains(needed, "OpenImageIO"));
  // Nor through another library: ldd resolves the whole tree.
  const std::string ldd = command_output("ldd '" + exe().string() + "'");
  ASSERT_NE(ldd.find("libc.so"), std::string::npos) << ldd;
  EXPECT_EQ(ldd.find("OpenImageIO"), std::string::npos) << ldd;
  // The module, next to the binary in the build tree, is where OIIO went
  // (and shows that the reader above would have seen it).
  const fs::path module = exe().parent_path() / "pathcast_oiio.so";
  ASSERT_TRUE(fs::exists(module));
  EXPECT_TRUE(any_contains(needed_libraries(module), "libOpenImageIO"));
}

TEST(ImageModule, CommandsThatReadNoImageNeverLoadIt) {
  const std::string out = scratch_dir() + "/untextured/frame_####.png";
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"--version"},
                                             {"sample", kAtriumPath},
                                             {"metrics", kAtriumPath},
                                             {"render", kScene, kShort, "-o", out, "--width", "32",
                                              "--height", "18", "--frames", "0", "--quiet"}}) {
    const RunResult r = run_tracing_loads(args);
    EXPECT_EQ(r.status, 0) << args[0] << ": " << r.err.substr(r.err.size() > 2000 ? r.err.size() - 2000 : 0);
    EXPECT_NE(r.err.find("calling init"), std::string::npos) << "LD_DEBUG=files reported nothing";
    EXPECT_EQ(r.err.find("pathcast_oiio"), std::string::npos) << args[0] << " loaded the image module";
    EXPECT_EQ(r.err.find("OpenImageIO"), std::string::npos) << args[0] << " loaded OpenImageIO";
  }
  EXPECT_TRUE(fs::exists(scratch_dir() + "/untextured/frame_0000.png"));
}

TEST(ImageModule, ATexturedSceneLoadsIt) {
  const RunResult r =
      run_tracing_loads({"render", kTextured, kShort, "-o", scratch_dir() + "/tex/frame_####.png", "--width",
                         "32", "--height", "18", "--frames", "0", "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err.substr(r.err.size() > 2000 ? r.err.size() - 2000 : 0);
  EXPECT_NE(r.err.find((exe().parent_path() / "pathcast_oiio.so").string()), std::string::npos);
  EXPECT_NE(r.err.find("libOpenImageIO"), std::string::npos);
}

// A copy of the binary in a folder of its own: no module beside it or in ../lib/pathcast.
fs::path lonely_binary() {
  const fs::path dir = fs::path(scratch_dir()) / "lonely" / "bin";
  fs::create_directories(dir);
  const fs::path copy = dir / "pathcast";
  if (!fs::exists(copy)) fs::copy_file(exe(), copy);
  return copy;
}

void expect_module_error(const RunResult& r, const std::string& file, const std::string& reason) {
  EXPECT_EQ(r.status, 70) << r.err;
  ASSERT_EQ(lines_of(r.err).size(), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("pathcast: ", 0), 0u) << r.err;
  // After the place that needed it, if any (a texture's material).
  const std::size_t at = r.err.find("cannot load the image module ");
  ASSERT_NE(at, std::string::npos) << r.err;
  EXPECT_NE(r.err.find(file, at), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(reason, at), std::string::npos) << r.err;
}

TEST(ImageModule, AMissingModuleIsOneLineExit70BeforeAnyOutput) {
  const fs::path copy = lonely_binary();
  const fs::path out = fs::path(scratch_dir()) / "lonely" / "out";
  const RunResult r = run_with(copy,
                               {"render", kTextured, kShort, "-o", (out / "frame_####.png").string(),
                                "--width", "32", "--height", "18", "--frames", "0"},
                               {{"PATHCAST_IMAGE_MODULE", ""}});
  expect_module_error(r, (copy.parent_path() / "pathcast_oiio.so").string(), "no such file");
  EXPECT_NE(r.err.find((copy.parent_path().parent_path() / "lib" / "pathcast" / "pathcast_oiio.so").string()),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out / "frame_0000.png"));

  // A video is read back from the frames: the module is loaded before the first one.
  const RunResult v = run_with(copy,
                               {"render", kScene, kShort, "-o", (out / "v_####.png").string(), "--width",
                                "32", "--height", "18", "--video", (out / "v.mp4").string()},
                               {{"PATHCAST_IMAGE_MODULE", ""}});
  if (v.err.find("ffmpeg") != std::string::npos) GTEST_SKIP() << "no ffmpeg: " << v.err;
  expect_module_error(v, (copy.parent_path() / "pathcast_oiio.so").string(), "no such file");
  EXPECT_FALSE(fs::exists(out / "v_0000.png"));

  // But a command that reads no image runs without it.
  EXPECT_EQ(run_with(copy, {"sample", kAtriumPath}, {{"PATHCAST_IMAGE_MODULE", ""}}).status, 0);
}

TEST(ImageModule, AModuleThatIsNoLibraryGivesDlopensReason) {
  const fs::path bogus = fs::path(scratch_dir()) / "bogus_oiio.so";
  std::ofstream(bogus) << std::string(200, 'x') << "\n";  // longer than an ELF header
  const RunResult r = run_with(exe(),
                               {"render", kTextured, kShort, "-o", scratch_dir() + "/bogus/frame_####.png",
                                "--width", "32", "--height", "18", "--frames", "0"},
                               {{"PATHCAST_IMAGE_MODULE", bogus.string()}});
  expect_module_error(r, bogus.string() + ": ", "invalid ELF header");
  EXPECT_FALSE(fs::exists(scratch_dir() + "/bogus/frame_0000.png"));
}

}  // namespace
}  // namespace pathcast::testing
