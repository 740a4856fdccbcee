# The ride simulator (aras-ridesim): the node and the files it reads besides the scenario.
node:
  startup_timeout: 2.0

dbc: ../can/motorcycle.dbc   # the vehicle's CAN database the emulated ECUs speak (relative to here)
plant: plant.yaml            # the motorcycle, when a scenario names none
