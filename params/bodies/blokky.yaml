# Revolve2 v1 standard robot `blokky` (revolve2.standards.modular_robots_v1.get('blokky'), revolve2 1.2.4)
core:
  left:
    type: hinge
    rotation: 1
  back:
    type: brick
    front:
      type: hinge
      rotation: 1
      attachment:
        type: hinge
        rotation: 3
        attachment:
          type: brick
          front:
            type: brick
            right:
              type: brick
              front:
                type: brick
              left:
                type: brick
          right:
            type: brick
            front:
              type: brick
              front:
                type: hinge
              right:
                type: brick
    right:
      type: hinge
      rotation: 1
