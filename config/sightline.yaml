# Sightline configuration. Every key is optional: a missing key takes the default shown here.
# Unknown keys and out-of-range values are errors that name the key and the line.

sensor:
  model: vlp16              # vlp16 | puck-hires | hdl32e; the product byte is checked against it
  min_range_m: 0.4          # returns nearer than this are the robot itself [m]
  max_range_m: 100.0        # VLP-16 rated range [m]
  cut_azimuth_deg: 0.0      # a revolution starts at the first firing past this azimuth [deg]
  max_points_per_scan: 120000   # preallocated; 300 RPM dual return needs about 116k
  max_firings_per_scan: 8000    # preallocated; 300 RPM dual return has 3600
  data_port: 2368           # UDP port of data packets
  position_port: 8308       # UDP port of position (GPS/PPS) packets
  bind_address: 0.0.0.0     # live input: local address to listen on
  allowed_source: ""        # live input: only accept packets from this address ("" = any)
  receive_buffer_bytes: 4194304   # SO_RCVBUF request; raise net.core.rmem_max to match
  # calibration:            # override the manual's table (one value per laser id)
  #   elevation_deg: [-15, 1, -13, 3, -11, 5, -9, 7, -7, 9, -5, 11, -3, 13, -1, 15]
  #   vertical_offset_mm: [11.2, -0.7, 9.7, -2.2, 8.1, -3.7, 6.6, -5.1, 5.1, -6.6, 3.7, -8.1, 2.2, -9.7, 0.7, -11.2]
