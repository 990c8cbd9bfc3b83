# cases/sphere-soft-block: everything but the contact interface, shared by case.yaml
# (FACT 0.001) and case-fact01.yaml (FACT 0.1). A rigid steel ball (a shell surface,
# R = 15 mm mid-surface, t = 2 mm, 44.2 g) strikes a soft rubber-like block at 5 m/s. The
# step is 0.25 us (dt_max: the step a stiff structure sets elsewhere in the model, an
# aircraft's in the report) while the block's own elements would take about 25 us: the
# situation of NASA/TM-2002-211944's rigid sphere on soft soil (the soft material's nodes
# are the slaves).
units: SI
mesh:
  - {generator: hex_block, part: block, min: [-0.025, -0.025, -0.025], max: [0.025, 0.025, 0.0],
     divisions: [20, 20, 10]}
  # Centre 16.5 mm above the block: the outer surface (R + t/2 = 16 mm) starts 0.5 mm above.
  - {generator: sphere_surface, part: ball, centre: [0, 0, 0.0165], radius: 0.015, divisions: 10}
parts:
  block: {material: rubber, section: solid}
  ball: {material: rigid_steel, section: ball_shell}
materials:
  rubber: {model: elastic, density: 1100, youngs_modulus: 5.0e6, poissons_ratio: 0.4}
  # Rigid: its shells only give the surface, the mass (their lumped masses) and the offset.
  rigid_steel: {model: rigid, density: 7850, youngs_modulus: 210.0e9, poissons_ratio: 0.3}
sections:
  # Stiffness-form hourglass control, the usual choice for soft elastic solids (the viscous
  # form damps the block's response).
  solid: {type: solid, hourglass: {form: stiffness, coefficient: 0.05}}
  ball_shell: {type: shell, thickness: 0.002}
boundary:
  - {type: fixed, nodes: block.zmin}
initial:
  - {type: velocity, parts: [ball], velocity: [0, 0, -5.0]}
time: {end: 3.0e-3, dt_max: 0.25e-6}
output:
  # Every step a row (the interval is the step): the raw force, spikes of a few steps
  # included (the FACT 0.1 penalty period 2 pi dt / sqrt(FACT) is 5.0 us, 20 steps).
  history: {interval: 0.25e-6}
  fields: {interval: 0.5e-3}
  probes:
    ball: {type: part, part: ball, quantities: [velocity, displacement]}
post: {cfc: 600, plots: false}
