mode: thesis
modalities: [camera, cloud]
rate: 10.0
timeout: 0.5
window: 5
prior_mean: 0.5
prior_std: 0.05
epsilon: 1.0e-6
process_noise: 0.0
threshold: 0.75
slow_threshold: 0.3
brake_threshold: 0.7
no_detection: missing
output_frame: base_link
