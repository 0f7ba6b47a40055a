#pragma once
// Reading a SafetyConfig from YAML (models/cell_safety.yaml). A target of its own,
// handjog::safety_yaml, above handjog::safety: the filter that runs every cycle links
// no YAML parser, and only the loaders (scenario, app, bench, tests) link this.

#include <string>

#include "safety/safety_config.h"

namespace handjog::safety {

// Loads the YAML config; throws InputError("FILE:LINE: what") on bad content.
SafetyConfig LoadSafetyConfig(const std::string& path);
// Same from text; `origin` names the source in messages.
SafetyConfig ParseSafetyConfig(const std::string& yaml, const std::string& origin);

}  // namespace handjog::safety
