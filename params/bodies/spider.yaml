# Revolve2 v1 standard robot `spider` (revolve2.standards.modular_robots_v1.get('spider'), revolve2 1.2.4)
core:
  front:
    type: hinge
    rotation: 1
    attachment:
      type: brick
      rotation: 3
      front:
        type: hinge
        attachment:
          type: brick
  left:
    type: hinge
    rotation: 1
    attachment:
      type: brick
      rotation: 3
      front:
        type: hinge
        attachment:
          type: brick
  back:
    type: hinge
    rotation: 1
    attachment:
      type: brick
      rotation: 3
      front:
        type: hinge
        attachment:
          type: brick
  right:
    type: hinge
    rotation: 1
    attachment:
      type: brick
      rotation: 3
      front:
        type: hinge
        attachment:
          type: brick
