# A short, cheap run for the campaign tests: hold the start pose for 0.1 s with noisy sensors.
name: campaign_base
duration: 0.1
trajectory: {kind: hold}
controller: {observer_kind: p}
plant: {sensors: {theta: {noise_stddev: 1.0e-5}, tau: {noise_stddev: 0.05}}}
output: {plots: false}
thresholds: {max_position_error: 0.01}
