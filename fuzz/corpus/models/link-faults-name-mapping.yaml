# Hary.
name: { per_stP3: 1.01, on_bump: 5 }
