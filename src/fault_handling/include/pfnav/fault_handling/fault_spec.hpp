#pragma once
// What `pfnav net add-faults` adds to a nominal net (docs/fault-handling.md, contract: the file).

#include <optional>
#include <string>
#include <vector>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/petri/net.hpp"

namespace pfnav::fault_handling {

// A place of the nominal net (or one a fault added) that a fault can interrupt, and the words
// `{activity}` stands for in the names of what interrupts it ("searching").
struct Activity {
  std::string place;
  std::string words;
  SourcePosition where;
};

// One place a fault adds: the recovery place of a `recover` fault, the sink of a `stop` fault.
struct FaultPlace {
  std::string id;  // empty: the next free `P<n>`
  std::string name;
  std::string words;  // its `{activity}` when a later fault interrupts it (may be empty)
  std::optional<petri::Point> at;
  SourcePosition where;
};

// A place named in the spec, where it is named.
struct PlaceRef {
  std::string id;
  SourcePosition where;
};

struct Fault {
  enum class Kind {
    kRecover,  // every source -> one place -> `resume` (a fall: get up, search again)
    kHold,     // every source -> a place of its own -> back to that source (a lost link)
    kStop,     // every source -> one sink place (a low battery: stop safely)
  };
  Kind kind = Kind::kRecover;
  std::string name;  // "fall": in messages and the proof
  // The sources: `from: all` (every activity, then every recover place with words made before)
  // or a list, less `except`.
  bool from_all = false;
  std::vector<PlaceRef> from;
  std::vector<PlaceRef> except;
  FaultPlace place;              // recover, stop
  std::string hold_name;         // hold: the name template of each hold place
  std::string enter;             // the name template of the transition into the fault place
  std::string leave;             // recover, hold: of the transition out of it
  PlaceRef resume;               // recover: where the way out leads
  petri::Point offset{0, -120};  // hold: where a hold place stands from its source
  SourcePosition where;
};

struct FaultSpec {
  std::string file;
  std::string net_id;    // empty: the nominal net's id + "-faults"
  std::string net_name;  // empty: the nominal net's name + " with fault handling"
  std::string comment;   // the header of the written PNML
  std::vector<Activity> activities;
  std::vector<Fault> faults;
};

// The fault spec in YAML `text` (the contents of `file`). InputError `file:line:col: error:
// [faults spec] ...` for unknown or missing keys, wrong types, a bad name template, a source
// twice. Place ids are checked against the net by add_faults, at the same positions.
FaultSpec parse_fault_spec(const std::string& text, const std::string& file);
FaultSpec read_fault_spec_file(const std::string& path);

}  // namespace pfnav::fault_handling
