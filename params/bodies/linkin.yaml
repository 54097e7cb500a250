# Revolve2 v1 standard robot `linkin` (revolve2.standards.modular_robots_v1.get('linkin'), revolve2 1.2.4)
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
            type: brick
            front:
              type: brick
            left:
              type: hinge
              attachment:
                type: hinge
            right:
              type: hinge
              rotation: 1
              attachment:
                type: hinge
                rotation: 3
                attachment:
                  type: hinge
                  attachment:
                    type: hinge
                    rotation: 1
                    attachment:
                      type: hinge
