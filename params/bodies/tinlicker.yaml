# Revolve2 v1 standard robot `tinlicker` (revolve2.standards.modular_robots_v1.get('tinlicker'), revolve2 1.2.4)
core:
  right:
    type: hinge
    rotation: 1
    attachment:
      type: hinge
      attachment:
        type: hinge
        attachment:
          type: hinge
          rotation: 3
          attachment:
            type: brick
            left:
              type: brick
              front:
                type: hinge
                rotation: 1
              right:
                type: brick
                front:
                  type: hinge
                  attachment:
                    type: brick
                    front:
                      type: hinge
                      rotation: 1
                    right:
                      type: brick
                      right:
                        type: hinge
                        rotation: 1
                left:
                  type: brick
