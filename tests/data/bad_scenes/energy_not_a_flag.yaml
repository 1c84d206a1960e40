gravity: [0.0, 0.0, -9.81]
materials:
  - {name: dem02_solid, density: 2600.0}
contact:
  law: linear_spring_dashpot
  k_n: 5.0e5
  e_n: 0.9
walls:
  - box: {min: [0.0, 0.0, 0.0], max: [1.0, 1.0, 1.0]}
particles:
  - {position: [0.5, 0.5, 0.5], velocity: [0.0, 0.0, 0.0], radius: 0.1, material: dem02_solid}
integrator: velocity_verlet
time_step: {fraction_of_collision_time: 1.0e-3}
end_time: 3.0
energy: yes
