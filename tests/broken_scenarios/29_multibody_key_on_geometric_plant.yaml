# expect: plant.stylet.shaft_link_count: not used when plant.driver is geometric
plant:
  stylet: {shaft_link_count: 12}
reference: {type: fixed, target_mm: [0, 0, 100]}
