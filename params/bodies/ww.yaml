# Revolve2 v1 standard robot `ww` (revolve2.standards.modular_robots_v1.get('ww'), revolve2 1.2.4)
core:
  back:
    type: hinge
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
            attachment:
              type: brick
              front:
                type: brick
                right:
                  type: hinge
                  rotation: 1
                  attachment:
                    type: brick
                    rotation: 3
                    left:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                        attachment:
                          type: hinge
                          rotation: 3
              left:
                type: hinge
