// posable-rig: any mesh file to a rigged, skinned GLB.
//
//   posable-rig IN -n N -o OUT.glb [--report report.json] [--render preview.png]

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include <base/huge_page_heap.h>
#include <editor/model_rig.h>
#include <scene/export.h>
#include <scene/import.h>

#include "rig_report.h"
#ifdef POSABLE_HAVE_RENDER
#include <render/preview.h>
#endif

namespace {

using posable::cli::PhaseTimes;

// Exit codes, one per kind of failure so scripts can tell them apart.
enum Exit : int {
  kOk = 0,
  kBadArguments = 2,
  kBadInput = 3,
  kRigFailed = 4,
  kCannotWrite = 5,
};

constexpr const char* usage_text = R"(usage: posable-rig IN -n N -o OUT.glb [options]

Rigs the model in IN (glTF .gltf/.glb, OBJ, PLY, OFF or STL) with N control handles and writes a
skinned binary glTF: the original meshes, materials and textures, a joint hierarchy placed where
the model is, and a skin of up to 8 influences per vertex.

options:
  -n, --handles N       number of handles (joints), 1 or more (default 20); clamped to what the
                        mesh allows, with a note
  -o, --output FILE     the GLB to write (required)
      --report FILE     also write a JSON report: counts, preparation, joints, phase times,
                        weight statistics
      --render FILE     also render a PNG preview of the rig (handles and weight colours)
  -j, --threads N       threads to use (default: one per hardware thread); the rig is the same
                        for any count
  -q, --quiet           print nothing but errors
  -h, --help            show this help

exit codes: 0 done, 2 bad arguments, 3 input unreadable or unusable, 4 rigging failed,
            5 output could not be written
)";

struct Arguments {
  std::string input;
  std::string output;
  std::string report;
  std::string render;
  int handles = 20;
  int threads = 0;
  bool quiet = false;
};

int usage_error(const std::string& message) {
  std::cerr << "posable-rig: " << message << "\n(run posable-rig --help for usage)\n";
  return kBadArguments;
}

// Parses argv; returns kOk to go on, or the exit code.
int parse(int argc, char** argv, Arguments& args, bool& help) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&](std::string& out) {
      if (i + 1 >= argc) return false;
      out = argv[++i];
      return true;
    };
    if (a == "-h" || a == "--help") {
      help = true;
      return kOk;
    } else if (a == "-q" || a == "--quiet") {
      args.quiet = true;
    } else if (a == "-n" || a == "--handles") {
      std::string n;
      if (!value(n)) return usage_error(a + " needs a number");
      char* end = nullptr;
      const long parsed = std::strtol(n.c_str(), &end, 10);
      if (end == n.c_str() || *end != '\0' || parsed < 1 || parsed > 65535) {
        return usage_error("the handle count must be a whole number from 1 to 65535, not '" + n +
                           "'");
      }
      args.handles = static_cast<int>(parsed);
    } else if (a == "-j" || a == "--threads") {
      std::string n;
      if (!value(n)) return usage_error(a + " needs a number");
      char* end = nullptr;
      const long parsed = std::strtol(n.c_str(), &end, 10);
      if (end == n.c_str() || *end != '\0' || parsed < 1 || parsed > 256) {
        return usage_error("the thread count must be a whole number from 1 to 256, not '" + n +
                           "'");
      }
      args.threads = static_cast<int>(parsed);
    } else if (a == "-o" || a == "--output") {
      if (!value(args.output)) return usage_error(a + " needs a file name");
    } else if (a == "--report") {
      if (!value(args.report)) return usage_error(a + " needs a file name");
    } else if (a == "--render") {
      if (!value(args.render)) return usage_error(a + " needs a file name");
    } else if (!a.empty() && a[0] == '-') {
      return usage_error("unknown option " + a);
    } else if (args.input.empty()) {
      args.input = a;
    } else {
      return usage_error("more than one input file: " + args.input + " and " + a);
    }
  }
  if (args.input.empty()) return usage_error("no input file");
  if (args.output.empty()) return usage_error("no output file (-o OUT.glb)");
  return kOk;
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Progress on stderr: one updating line on a terminal, nothing when redirected.
posable::rigging::Progress progress_line(const char* phase, bool quiet) {
  if (quiet || !isatty(STDERR_FILENO)) return {};
  return [phase](double f) {
    std::fprintf(stderr, "\r%s %3d%%", phase, static_cast<int>(100.0 * f));
    std::fflush(stderr);
    return true;
  };
}

void end_progress_line(bool quiet) {
  if (!quiet && isatty(STDERR_FILENO)) std::fprintf(stderr, "\r\033[K");
}

}  // namespace

int main(int argc, char** argv) {
  posable::restart_with_huge_page_heap(argv);
  Arguments args;
  bool help = false;
  if (const int code = parse(argc, argv, args, help); code != kOk) return code;
  if (help) {
    std::cout << usage_text;
    return kOk;
  }

  PhaseTimes times;
  const auto begin = std::chrono::steady_clock::now();
  auto start = begin;
  // The images go out as they came in: only the preview draws them, so only it needs them decoded.
  posable::scene::LoadResult loaded = posable::scene::load_model(
      args.input, {},
      args.render.empty() ? posable::scene::Images::encoded : posable::scene::Images::base_color);
  times.load = seconds_since(start);
  if (!loaded.ok()) {
    std::cerr << "posable-rig: " << loaded.error << "\n";
    return kBadInput;
  }
  posable::scene::Model& model = loaded.model;
  if (!args.quiet) {
    for (const std::string& w : loaded.warnings) std::cerr << "posable-rig: note: " << w << "\n";
  }

  posable::rigging::RiggerOptions options;
  options.threads = args.threads;
  auto created =
      posable::editor::ModelRigger::create(model, progress_line("preparing", args.quiet), options);
  end_progress_line(args.quiet);
  if (!created.rigger) {
    std::cerr << "posable-rig: " << args.input << ": " << created.error << "\n";
    return kBadInput;
  }
  times.preprocessing = seconds_since(start);

  posable::rigging::RigResult rigged =
      created.rigger->rig(model, args.handles, progress_line("skinning", args.quiet));
  end_progress_line(args.quiet);
  if (!rigged.ok()) {
    std::cerr << "posable-rig: " << args.input << ": rigging failed: " << rigged.error << "\n";
    return kRigFailed;
  }
  const posable::rigging::RigReport& report = rigged.rig.report;
  times.rig_generation = report.rig_seconds;
  times.skinning = report.skin_seconds;

  start = std::chrono::steady_clock::now();
  if (const posable::Status saved = posable::scene::save_glb(model, args.output); !saved) {
    std::cerr << "posable-rig: " << saved.message() << "\n";
    return kCannotWrite;
  }
  times.save = seconds_since(start);
  times.post_processing = report.post_seconds + times.save;
  times.total = seconds_since(begin);

  if (!args.render.empty()) {
#ifdef POSABLE_HAVE_RENDER
    if (const std::string error =
            posable::render::render_rig_preview(model, args.render, 1024, 768);
        !error.empty()) {
      std::cerr << "posable-rig: " << error << "\n";
      return kCannotWrite;
    }
#else
    std::cerr << "posable-rig: this build has no renderer; --render is not available\n";
    return kBadArguments;
#endif
  }

  if (!args.report.empty()) {
    const std::string text =
        posable::cli::rig_report(args.input, model, created.rigger->rigger().preparation(), report,
                                 times, loaded.warnings)
            .dump(2) +
        "\n";
    if (const std::string error = posable::cli::write_file_atomically(args.report, text);
        !error.empty()) {
      std::cerr << "posable-rig: " << error << "\n";
      return kCannotWrite;
    }
  }

  if (!args.quiet) {
    for (const std::string& note : report.notes) std::cerr << "posable-rig: note: " << note << "\n";
    std::printf("%s: %zu vertices, %d handles (%d root%s) -> %s\n", args.input.c_str(),
                model.vertex_count(), report.handles, report.roots, report.roots == 1 ? "" : "s",
                args.output.c_str());
    std::printf("  preprocessing %.3f s, rig %.3f s, skinning %.3f s, post-processing %.3f s\n",
                times.preprocessing, times.rig_generation, times.skinning, times.post_processing);
  }
  return kOk;
}
