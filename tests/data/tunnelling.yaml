# A fast particle (50 m/s) against a soft floor with a step of 3 ms: it moves 1.5 radii per step
# and would pass through the floor; the run must stop and say so.
materials: [{name: m, density: 2600}]
contact: {k_n: 5.0e4, e_n: 0.9}
walls: [{plane: {point: [0, 0, 0], normal: [0, 0, 1], name: floor}}]
particles: [{position: [0, 0, 0.2], velocity: [0, 0, -50], radius: 0.1, material: m}]
integrator: velocity_verlet
time_step: {value: 3.0e-3}
end_time: 1.0
# The check before the run would refuse this step; switched off so that the run-time detection
# is what is tested.
stability_check: off
