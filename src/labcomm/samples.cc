#include "labcomm/samples.h"

#include <cstdlib>
#include <cstdio>
#include <exception>
#include <vector>

#include "core/check.h"

namespace handjog::labcomm {

const ProjectSamples& Samples() {
  static const ProjectSamples samples = [] {
    std::vector<SampleDecl> d;
    try {
      d = ParseLc(kSamplesLc, "labcomm/samples.h");
    } catch (const std::exception& e) {
      // an invariant of the source code, not input: fail loudly
      std::fprintf(stderr, "handjog: invalid built-in LabComm samples: %s\n", e.what());
      std::abort();
    }
    HANDJOG_CHECK(d.size() == 4, "the built-in LabComm samples must declare 4 samples");
    return ProjectSamples{d[0], d[1], d[2], d[3]};
  }();
  return samples;
}

void ToValue(const LegacySample& s, Value* v) noexcept {
  for (int i = 0; i < 7; ++i) v->items[0].items[i].real = s.data[i];
  v->items[1].integer = s.jogbyjoint;
}

void ToValue(const JointSample& s, Value* v) noexcept {
  for (int i = 0; i < 6; ++i) {
    v->items[0].items[i].real = s.position[i];
    v->items[1].items[i].real = s.velocity[i];
  }
  v->items[2].real = s.gripper;
  v->items[3].integer = s.sequence;
  v->items[4].integer = s.stamp_ns;
}

void FromValue(const Value& v, LegacySample* s) noexcept {
  for (int i = 0; i < 7; ++i) s->data[i] = v.items[0].items[i].real;
  s->jogbyjoint = static_cast<std::int32_t>(v.items[1].integer);
}

void FromValue(const Value& v, JointSample* s) noexcept {
  for (int i = 0; i < 6; ++i) {
    s->position[i] = v.items[0].items[i].real;
    s->velocity[i] = v.items[1].items[i].real;
  }
  s->gripper = v.items[2].real;
  s->sequence = v.items[3].integer;
  s->stamp_ns = v.items[4].integer;
}

}  // namespace handjog::labcomm
