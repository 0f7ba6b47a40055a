// handjog trace expand FILE -o OUT.jsonl [--rate HZ]

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "app/commands.h"
#include "core/errors.h"
#include "hand/leap_json.h"
#include "hand/trace.h"

namespace handjog::app {
namespace {

struct ExpandArgs {
  std::string file;
  std::string out;
  double rate = 0.0;
};

int Expand(const ExpandArgs& a) {
  const hand::Trace trace = hand::LoadTraceFile(a.file, a.rate);
  // write beside the target, then rename: a half-written file is never visible
  const std::string tmp = a.out + ".tmp";
  {
    std::ofstream o(tmp);
    if (!o) throw InputError(a.out, 0, "cannot write the output file");
    hand::WriteTraceJsonl(trace, o);
    if (!o) throw InputError(a.out, 0, "cannot write the output file");
  }
  std::filesystem::rename(tmp, a.out);
  std::printf("%zu frames at %.1f Hz (%.3f s) -> %s\n", trace.frames.size(), trace.rate_hz,
              trace.duration_s, a.out.c_str());
  return kExitOk;
}

}  // namespace

void AddTraceCommand(CLI::App& app, Commands* out) {
  CLI::App* trace = app.add_subcommand("trace", "work with hand traces");
  trace->require_subcommand(1);
  auto args = std::make_shared<ExpandArgs>();
  CLI::App* expand = trace->add_subcommand("expand", "expand a scripted trace to Leap v6 JSON Lines");
  expand->add_option("file", args->file, "trace file (traces/*.yaml)")->required();
  expand->add_option("-o,--output", args->out, "output .jsonl file")->required();
  expand->add_option("--rate", args->rate, "frame rate in Hz (default: the trace's own)");
  out->push_back({expand, [args] { return Expand(*args); }});
}

}  // namespace handjog::app
