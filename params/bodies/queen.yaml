# Revolve2 v1 standard robot `queen` (revolve2.standards.modular_robots_v1.get('queen'), revolve2 1.2.4)
core:
  back:
    type: hinge
    rotation: 1
  right:
    type: hinge
    rotation: 1
    attachment:
      type: hinge
      attachment:
        type: hinge
        rotation: 3
        attachment:
          type: brick
          left:
            type: hinge
          right:
            type: brick
            front:
              type: brick
              left:
                type: hinge
              right:
                type: hinge
            right:
              type: brick
              front:
                type: hinge
                rotation: 1
                attachment:
                  type: hinge
