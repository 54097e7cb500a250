# Revolve2 v1 standard robot `squarish` (revolve2.standards.modular_robots_v1.get('squarish'), revolve2 1.2.4)
core:
  back:
    type: hinge
    attachment:
      type: brick
      front:
        type: hinge
      left:
        type: hinge
        rotation: 1
        attachment:
          type: brick
          rotation: 3
          left:
            type: brick
            front:
              type: hinge
            left:
              type: hinge
              rotation: 1
            right:
              type: hinge
              rotation: 1
              attachment:
                type: brick
                rotation: 3
                left:
                  type: brick
                  left:
                    type: brick
