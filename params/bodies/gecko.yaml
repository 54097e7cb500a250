# Revolve2 v1 standard robot `gecko` (revolve2.standards.modular_robots_v1.get('gecko'), revolve2 1.2.4)
core:
  left:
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
        rotation: 1
        attachment:
          type: brick
          rotation: 3
          left:
            type: hinge
            attachment:
              type: brick
          right:
            type: hinge
            attachment:
              type: brick
  right:
    type: hinge
    attachment:
      type: brick
