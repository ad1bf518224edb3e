# expect: plant.stylet: unknown key for plant.driver geometric; expected one of: driver, discretization
plant:
  stylet: {shaft_link_count: 12}
reference: {type: fixed, target_mm: [0, 0, 100]}
