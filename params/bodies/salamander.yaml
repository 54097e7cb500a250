# Revolve2 v1 standard robot `salamander` (revolve2.standards.modular_robots_v1.get('salamander'), revolve2 1.2.4)
core:
  left:
    type: hinge
    rotation: 1
    attachment:
      type: hinge
      rotation: 3
  back:
    type: hinge
    rotation: 1
    attachment:
      type: brick
      rotation: 3
      front:
        type: brick
        front:
          type: hinge
          rotation: 1
          attachment:
            type: brick
            rotation: 3
            front:
              type: brick
              front:
                type: brick
                front:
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
                      left:
                        type: brick
                left:
                  type: hinge
              left:
                type: hinge
            left:
              type: hinge
              attachment:
                type: brick
                front:
                  type: hinge
                  rotation: 1
                  attachment:
                    type: hinge
                    rotation: 3
                left:
                  type: brick
        left:
          type: hinge
      left:
        type: hinge
  right:
    type: hinge
