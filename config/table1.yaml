# The paper's Table 1 cluster filters, for comparison with the tuned defaults of sightline.yaml
# (docs/simulation.md, "Table 1 against the tuned defaults"). Every key not given here takes the
# default of sightline.yaml; the other perception parameters there already are Table 1's.
#   build/bin/sightline replay --config config/table1.yaml ...
perception:
  filters:
    volume_min_m3: 0.01       # V_min [m^3]
    volume_max_m3: 0.8        # V_max [m^3]
    points_min: 50            # n_min: pixels of the cluster, at every range
    points_max: 5000          # n_max
    normal_std_min: 0.01      # sigma
    points_full_range_m: 0.0  # no range-scaled point minimum
    points_min_far: 0
    normal_std_max: 1.0       # no ceiling on the normal spread
    intensity_mean_min: 0.0   # no mean-intensity floor
    height_max_m: 0.0         # no height limit
    thickness_ratio_min: 0.0  # no flatness test
