# Revolve2 v1 standard robot `garrix` (revolve2.standards.modular_robots_v1.get('garrix'), revolve2 1.2.4)
core:
  front:
    type: hinge
    rotation: 1
  left:
    type: hinge
    rotation: 1
    attachment:
      type: hinge
      attachment:
        type: hinge
        rotation: 3
        attachment:
          type: brick
          front:
            type: brick
          left:
            type: hinge
            attachment:
              type: brick
              front:
                type: hinge
                rotation: 1
              left:
                type: hinge
                attachment:
                  type: hinge
                  rotation: 1
                  attachment:
                    type: hinge
                    rotation: 3
                    attachment:
                      type: brick
              right:
                type: hinge
                rotation: 1
