materials:
  - {name: a, density: [1
