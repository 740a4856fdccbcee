# The ride monitor (components/monitor, aras-monitor): the demo's timeline and summary. Only the
# node section: every input (aras/warning, aras/hmi/command, aras/sim/truth, aras/cw/preview) is
# optional, and the timeline is what arrives.
node:
  startup_timeout: 5.0      # [s] 0.01-600
