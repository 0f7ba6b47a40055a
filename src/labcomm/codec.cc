#include "labcomm/codec.h"

namespace handjog::labcomm {

const char* VersionName(Version v) {
  switch (v) {
    case Version::k2006: return "2006";
    case Version::k2013: return "2013";
    case Version::k2014Pre: return "2014-pre";
    case Version::k2014: return "2014";
  }
  return "?";
}

std::optional<Version> ParseVersionName(const std::string& name) {
  for (Version v : {Version::k2006, Version::k2013, Version::k2014Pre, Version::k2014})
    if (name == VersionName(v)) return v;
  return std::nullopt;
}

const char* VersionString(Version v) {
  switch (v) {
    case Version::k2006: return "";
    case Version::k2013: return "LabComm2013";
    case Version::k2014Pre: return "LabComm2014";
    case Version::k2014: return "LabComm2014.v1";
  }
  return "";
}

}  // namespace handjog::labcomm
