# Harsher than the paper: falls five times as likely.
name: harsh
falls: { per_step: 0.01, on_bump: 0.5 }
