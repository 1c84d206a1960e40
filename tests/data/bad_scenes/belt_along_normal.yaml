# A floor whose surface_velocity has a part along the normal: a plane wall's surface moves in its
# plane (a belt); a velocity along the normal would move the plane (a piston), refused.
materials:
  - {name: m, density: 2600.0}
contact: {k_n: 5.0e5, e_n: 0.9, tangential: {law: linear, k_t_ratio: 1.0, friction: 0.5}}
walls:
  - plane: {point: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0], surface_velocity: [1.0, 0.0, 0.1]}
particles:
  - {position: [0.0, 0.0, 0.5], radius: 0.1, material: m}
gravity: [0.0, 0.0, -9.81]
integrator: velocity_verlet
time_step: {value: 1.0e-4}
end_time: 1.0
