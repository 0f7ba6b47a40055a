#include "scenario/teach_hook.h"

#include <utility>

namespace handjog::scenario {

namespace {

teach::LibraryHostConfig HostConfig(const stack::StackConfig& c, std::string cell,
                                    std::int64_t epoch_unix_s) {
  teach::LibraryHostConfig h;
  h.robot = c.robot;
  h.safety = c.safety;
  h.period_s = c.period_s;
  h.cell = std::move(cell);
  h.epoch_unix_s = epoch_unix_s;
  return h;
}

}  // namespace

TeachHook::TeachHook(stack::ControlStack* stack, const std::string& dir, std::string cell,
                     std::int64_t epoch_unix_s, std::FILE* echo)
    : stack_(stack),
      library_(dir, teach::LibraryOpen::kCreate),   // recordings may start a library
      host_(&stack->teach(), &library_, HostConfig(stack->config(), std::move(cell), epoch_unix_s)),
      echo_(echo) {
  stack_->SetActionCatalog(&host_.catalog());
}

TeachHook::~TeachHook() { stack_->SetActionCatalog(nullptr); }

void TeachHook::AfterCycle(TimeNs now) {
  const std::string what = host_.AfterCycle(now);
  if (echo_ != nullptr && !what.empty()) {
    // the host's failures already say "teach: "
    const char* prefix = what.rfind("teach: ", 0) == 0 ? "" : "teach: ";
    std::fprintf(echo_, "%s%s\n", prefix, what.c_str());
    std::fflush(echo_);
  }
}

}  // namespace handjog::scenario
