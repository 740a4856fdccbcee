# The recorder (components/record, aras-record). Units in brackets; an unknown key is an error.
node:
  startup_timeout: 2.0      # [s]

record:
  topics: ["aras/*"]        # topic patterns: '*' any characters, '?' one
  output: ride.mcap         # the first file (relative to the working directory); --output
  compression: zstd         # none | zstd | lz4
  compression_level: 0      # zstd 1-19, lz4 0-12, 0: the codec's default [-]
  chunk_size: 1048576       # a chunk is compressed and written at this size [B]
  chunk_duration: 1.0       # and at least this often: killed, at most this much is lost [s]
  queue_capacity: 4096      # samples between the bus and the file thread; full: dropped, counted
  sample_reserve: 1024      # the queue holds queue_capacity x this many payload bytes, shared [B]
  rotate_size: 0            # a new file past this size, 0 never [B]
  rotate_duration: 0.0      # a new file past this much log time, 0 never [s]
