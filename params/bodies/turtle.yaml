# Revolve2 v1 standard robot `turtle` (revolve2.standards.modular_robots_v1.get('turtle'), revolve2 1.2.4)
core:
  left:
    type: brick
    left:
      type: hinge
      rotation: 1
      attachment:
        type: hinge
        rotation: 3
        attachment:
          type: brick
          front:
            type: brick
          left:
            type: hinge
            rotation: 1
          right:
            type: hinge
            attachment:
              type: brick
              front:
                type: brick
              left:
                type: hinge
                rotation: 1
                attachment:
                  type: hinge
                  rotation: 3
              right:
                type: hinge
                attachment:
                  type: brick
                  left:
                    type: hinge
                    rotation: 1
                    attachment:
                      type: hinge
                      rotation: 3
                      attachment:
                        type: hinge
                        attachment:
                          type: hinge
                  right:
                    type: hinge
    right:
      type: hinge
