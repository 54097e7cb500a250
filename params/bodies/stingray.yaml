# Revolve2 v1 standard robot `stingray` (revolve2.standards.modular_robots_v1.get('stingray'), revolve2 1.2.4)
core:
  back:
    type: hinge
    rotation: 1
  right:
    type: hinge
    rotation: 1
    attachment:
      type: hinge
      rotation: 3
      attachment:
        type: brick
        front:
          type: brick
          front:
            type: hinge
            rotation: 1
          left:
            type: hinge
            attachment:
              type: brick
              front:
                type: hinge
                attachment:
                  type: brick
              right:
                type: hinge
                rotation: 1
          right:
            type: hinge
            rotation: 1
        left:
          type: hinge
        right:
          type: brick
