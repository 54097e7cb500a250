# Revolve2 v1 standard robot `zappa` (revolve2.standards.modular_robots_v1.get('zappa'), revolve2 1.2.4)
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
        attachment:
          type: hinge
          rotation: 3
          attachment:
            type: hinge
            attachment:
              type: brick
              front:
                type: hinge
                attachment:
                  type: hinge
              left:
                type: hinge
                rotation: 1
                attachment:
                  type: brick
                  rotation: 3
                  front:
                    type: hinge
                  left:
                    type: hinge
                    attachment:
                      type: brick
