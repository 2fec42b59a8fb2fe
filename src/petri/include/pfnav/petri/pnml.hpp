#pragma once
// PNML (ISO/IEC 15909-2) place/transition nets: read and write.

#include <string>
#include <string_view>

#include "pfnav/petri/net.hpp"

namespace pfnav::petri {

// Parses PNML text; `file` names the source in diagnostics. Throws pfnav::InputError with
// `file:line:col` diagnostics for malformed XML, unknown arc endpoints, duplicate ids, bad
// markings or weights. Nested pages and reference nodes are flattened; tool-specific blocks
// are ignored; a missing marking is 0 and a missing inscription 1.
Net read_pnml(std::string_view text, const std::string& file = "<input>");
Net read_pnml_file(const std::string& path);

struct PnmlWriteOptions {
  std::string comment;  // an XML comment after the declaration (may not contain "--")
  std::string page_id = "page0";
};

// Canonical PNML text: one page; places, then transitions, then arcs (each transition's inputs,
// then its outputs), in the net's order; one line per name, position and marking; arc ids
// `source-target`. Reading it back gives the same net, and writing that the same text.
std::string write_pnml(const Net& net, const PnmlWriteOptions& options = {});

// Graphviz DOT: places as circles with their tokens, transitions as boxes; PNML positions are
// kept as pinned `pos` attributes (use `neato -n`) when every node has one.
std::string write_dot(const Net& net);

}  // namespace pfnav::petri
