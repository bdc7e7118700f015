#pragma once
// The one validation of a resolved case's physical and numerical values, shared by gencase
// (on the case it writes) and solve (on every case it reads, fresh or restart, after its
// command-line overrides). Backends keep only the guards that protect their own memory.
//
// Each failure is one line:
//   WHERE: SECTION KEY = VALUE: expected ALLOWED
// WHERE is the file (with its line, where the caller knows it) or the command-line option that
// replaced the value; SECTION KEY is the field as CASE.xml names it (`constants dp`,
// `parameter TimeOut`, `simulationdomain posmin.x`, `particles normals`). The rules and their
// ranges are listed in docs/FORMATS.md ("What gencase and solve refuse").
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "common/case_description.h"
#include "common/particle_file.h"

namespace sph {

// Where a case's values come from, for the messages.
struct CaseOrigin {
  std::string file;  // the case file: CASE_Def.xml (gencase) or CASE.xml (solve)
  // Field key (a constant's or parameter's key as CASE.xml writes it; "posmin", "posmax" for the
  // simulation domain) -> where it was given ("FILE:LINE"), or the option that overrides it
  // ("--tout"). Fields not listed are the file's.
  std::map<std::string, std::string, std::less<>> fields;

  const std::string& of(std::string_view key) const {
    const auto it = fields.find(key);
    return it == fields.end() ? file : it->second;
  }
};

struct CaseCheck {
  std::vector<std::string> errors;    // one line each
  std::vector<std::string> warnings;  // one line each: the case runs, but likely not as meant
};

// Checks `cd`; with `particles` (the case's initial particles: gencase's, or CASE.bin) also
// that the simulation domain contains every particle and that they carry the normals an mDBC
// needs. A restart passes none: its snapshot is the solver's own state (fluid that left the
// domain was excluded; a moving boundary may have moved beyond it).
CaseCheck check_case(const CaseDescription& cd, const CaseOrigin& origin, const ParticleArrays* particles);

// check_case, then throws sph::Error with every error, one per line, when there is any;
// returns the warnings.
std::vector<std::string> validate_case(const CaseDescription& cd, const CaseOrigin& origin,
                                       const ParticleArrays* particles);

}  // namespace sph
