# Revolve2 v1 standard robot `park` (revolve2.standards.modular_robots_v1.get('park'), revolve2 1.2.4)
core:
  back:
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
            rotation: 3
          left:
            type: hinge
            attachment:
              type: brick
              front:
                type: hinge
                attachment:
                  type: brick
              left:
                type: brick
              right:
                type: hinge
                rotation: 3
          right:
            type: hinge
            rotation: 3
        left:
          type: hinge
        right:
          type: brick
