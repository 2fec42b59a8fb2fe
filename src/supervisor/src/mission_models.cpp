#include "pfnav/supervisor/mission_models.hpp"

#include "pfnav/common/data_path.hpp"
#include "pfnav/fuzzy/fll.hpp"

namespace pfnav::supervisor {

namespace {

std::string fis_of(const MissionFile& m) {
  return m.fis_path.empty() ? shipped_model("wall-follower.fll") : m.fis_path;
}

}  // namespace

std::string shipped_model(const std::string& file) {
  const auto found = find_data_file("models/" + file);
  if (found.empty())
    throw InputError(Diagnostic{file,
                                {},
                                "io",
                                "shipped model missing from every data folder",
                                "looked in " + data_roots_text() + " (set PFNAV_DATA_DIR)"});
  return found.string();
}

MissionSources::MissionSources(const std::string& mission_name_or_path)
    : mission(read_mission_file(resolve_mission(mission_name_or_path))),
      ir(perception::read_ir_calibration(shipped_model("ir-calibration.csv"))),
      fis_path(fis_of(mission)),
      fis(read_named_file(mission, "fis", fis_path, mission.fis_at,
                          [](const std::string& p) { return fuzzy::read_fll_file(p); })) {}

MissionModels::MissionModels(const MissionSources& s)
    : mission(s.mission),
      ir(s.ir),
      fis_path(s.fis_path),
      navigator(s.fis, fis_path,
                mission.fis_paper_semantics ? fuzzy::WeightedSemantics::kPerTerm
                                            : fuzzy::WeightedSemantics::kPerRule) {}

}  // namespace pfnav::supervisor
