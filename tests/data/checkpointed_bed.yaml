# 27 unequal spheres thrown about in a box under tilted gravity (pair contacts on a Verlet
# list, wall contacts), with a trajectory, VTK frames and checkpoints: the run the checkpoint
# tests stop with SIGTERM and resume (tests/cli/sigterm_then_resume.sh).
gravity: [1.0, 0.5, -9.81]
materials: [{name: s, density: 2600.0}]
contact: {k_n: 5.0e5, e_n: 0.9}
walls: [{box: {min: [0, 0, 0], max: [1, 1, 1]}}]
neighbor_search: {method: verlet_list}
particles:
  - {position: [0.2343, 0.2527, 0.2422], velocity: [0.208, 0.251, -0.869], radius: 0.0403, material: s}
  - {position: [0.2702, 0.2356, 0.4841], velocity: [0.991, -0.059, 0.673], radius: 0.0495, material: s}
  - {position: [0.2583, 0.2290, 0.7581], velocity: [0.736, 0.046, 0.483], radius: 0.0534, material: s}
  - {position: [0.2238, 0.5155, 0.2555], velocity: [-0.397, -0.938, 0.731], radius: 0.0495, material: s}
  - {position: [0.2631, 0.5227, 0.5128], velocity: [0.842, -0.210, 0.602], radius: 0.0489, material: s}
  - {position: [0.2761, 0.5227, 0.7258], velocity: [-0.728, -0.566, 0.931], radius: 0.0487, material: s}
  - {position: [0.2576, 0.7381, 0.2504], velocity: [-0.228, -0.298, 0.170], radius: 0.0517, material: s}
  - {position: [0.2743, 0.7609, 0.5257], velocity: [0.713, 0.982, 0.343], radius: 0.0433, material: s}
  - {position: [0.2716, 0.7779, 0.7743], velocity: [0.138, 0.428, -0.578], radius: 0.0566, material: s}
  - {position: [0.5044, 0.2371, 0.2238], velocity: [0.708, 0.980, -0.823], radius: 0.0560, material: s}
  - {position: [0.4946, 0.2290, 0.4876], velocity: [0.538, 0.746, -0.912], radius: 0.0523, material: s}
  - {position: [0.4727, 0.2631, 0.7399], velocity: [0.762, 0.961, 0.011], radius: 0.0600, material: s}
  - {position: [0.4886, 0.4746, 0.2560], velocity: [-0.937, -0.605, -0.184], radius: 0.0522, material: s}
  - {position: [0.4794, 0.4725, 0.5221], velocity: [-0.372, 0.917, 0.793], radius: 0.0476, material: s}
  - {position: [0.4976, 0.5012, 0.7586], velocity: [0.191, 0.119, 0.240], radius: 0.0588, material: s}
  - {position: [0.5004, 0.7459, 0.2632], velocity: [-0.525, -0.398, 0.956], radius: 0.0504, material: s}
  - {position: [0.5029, 0.7207, 0.4949], velocity: [0.160, -0.960, 0.232], radius: 0.0526, material: s}
  - {position: [0.4736, 0.7576, 0.7480], velocity: [0.359, -0.295, 0.414], radius: 0.0548, material: s}
  - {position: [0.7213, 0.2236, 0.2606], velocity: [0.927, -0.498, -0.087], radius: 0.0519, material: s}
  - {position: [0.7392, 0.2418, 0.4888], velocity: [-0.262, 0.191, -0.399], radius: 0.0475, material: s}
  - {position: [0.7663, 0.2216, 0.7542], velocity: [0.470, -0.380, -0.555], radius: 0.0561, material: s}
  - {position: [0.7343, 0.4812, 0.2461], velocity: [0.396, -0.796, -0.356], radius: 0.0467, material: s}
  - {position: [0.7700, 0.4963, 0.5213], velocity: [-0.661, -0.327, 0.300], radius: 0.0577, material: s}
  - {position: [0.7471, 0.4835, 0.7273], velocity: [0.059, -0.618, 0.614], radius: 0.0568, material: s}
  - {position: [0.7310, 0.7367, 0.2684], velocity: [0.284, 0.613, -0.309], radius: 0.0426, material: s}
  - {position: [0.7375, 0.7676, 0.4863], velocity: [-0.307, -0.166, -0.160], radius: 0.0482, material: s}
  - {position: [0.7752, 0.7294, 0.7203], velocity: [0.887, 0.760, 0.974], radius: 0.0487, material: s}
integrator: velocity_verlet
time_step: {fraction_of_collision_time: 1.0e-2}
end_time: 20.0
outputs:
  vtk: {folder: out/checkpointed_bed, every_time: 0.5}
  trajectory_csv: {file: out/checkpointed_bed/trajectory.csv, every_time: 0.1}
checkpoint: {file: out/checkpointed_bed/checkpoint.h5, every_time: 2.0}
