# A conical hopper read from an STL file (a `mesh` wall, doc/physics.md section 22): a cylinder of
# radius 30 mm on a cone narrowing to an orifice of radius 9 mm, 48 flat facets round (binary
# STL, tools/meshes/make_hopper_stl.py). 400 glass spheres of radius 1.5 mm are poured in and
# discharge through the orifice into the outlet below, which logs each as it leaves. Where a
# sphere crosses an edge or a corner between coplanar triangles one of them pushes it; in a kink
# between two facets both may (doc/physics.md section 22, with that section's known fault at
# shallow kinks). Open out/mesh_hopper/particles.pvd and walls.vtp in ParaView.
gravity: [0.0, 0.0, -9.81]
materials:
  - {name: glass, density: 2500.0}
contact:
  law: linear_spring_dashpot
  k_n: 2.0e3          # N/m
  e_n: 0.5
  tangential: {law: linear, k_t_ratio: 0.8, damping: 0.5, friction: 0.4}
walls:
  - mesh: {file: ../meshes/hopper.stl, name: hopper}
insert:
  - region: {cylinder: {base: [0.0, 0.0, 0.045], axis: [0.0, 0.0, 1.0], radius: 0.027,
                        length: 0.08}}
    count: 400
    radius: 0.0015
    material: glass
    seed: 5
outlets:
  - {name: below, region: {half_space: {point: [0.0, 0.0, -0.02], normal: [0.0, 0.0, -1.0]}}}
integrator: velocity_verlet
time_step: {fraction_of_collision_time: 0.02}
end_time: 0.5
energy: true
outputs:
  vtk: {folder: out/mesh_hopper, every_time: 0.01}
  discharge_csv: {file: out/mesh_hopper/discharge.csv}
