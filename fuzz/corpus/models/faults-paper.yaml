# The failures the paper reports (§5: link faults, bad walking, falls). Falls only, until the
# link exists (issue 6): a hazard per step that makes the paper's mission, without fault
# handling, fail about as often as the paper's runs did (docs/supervisor.md).
name: paper
falls: { per_step: 0.0008, on_bump: 0.08 }
