# Revolve2 v1 standard robot `insect` (revolve2.standards.modular_robots_v1.get('insect'), revolve2 1.2.4)
core:
  right:
    type: hinge
    rotation: 1
    attachment:
      type: hinge
      rotation: 3
      attachment:
        type: brick
        front:
          type: hinge
          rotation: 1
        left:
          type: hinge
          rotation: 1
          attachment:
            type: brick
            rotation: 3
            front:
              type: hinge
              rotation: 1
            right:
              type: hinge
              attachment:
                type: hinge
                attachment:
                  type: hinge
                  rotation: 1
        right:
          type: hinge
