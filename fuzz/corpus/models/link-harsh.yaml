# Every fault kind at once, for tests and for seeing what the protocol survives.
name: harsh
loss: { good: 0.05, bad: 0.8, enter_bad: 0.05, leave_bad: 0.25 }
bit_error_rate: 0.0002   # per bit: ~15 % of 90-byte sensor frames arrive corrupted
duplicate: 0.05
reorder: 0.05            # held back 30 ms
delay_ms: 5
jitter_ms: 10
outage: { every_s: 20, duration_s: 2 }
byte_drop: 0.001         # UART overruns
