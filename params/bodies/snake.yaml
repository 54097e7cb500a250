# Revolve2 v1 standard robot `snake` (revolve2.standards.modular_robots_v1.get('snake'), revolve2 1.2.4)
core:
  left:
    type: hinge
    attachment:
      type: brick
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
                              front:
                                type: hinge
                                rotation: 1
