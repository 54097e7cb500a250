# Revolve2 v1 standard robot `pentapod` (revolve2.standards.modular_robots_v1.get('pentapod'), revolve2 1.2.4)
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
            front:
              type: hinge
              rotation: 1
              attachment:
                type: brick
                rotation: 3
                front:
                  type: hinge
                  rotation: 1
                  attachment:
                    type: brick
                    rotation: 3
                    left:
                      type: hinge
                    right:
                      type: hinge
                left:
                  type: brick
                right:
                  type: hinge
            left:
              type: hinge
