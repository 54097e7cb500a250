# Revolve2 v1 standard robot `longleg` (revolve2.standards.modular_robots_v1.get('longleg'), revolve2 1.2.4)
core:
  left:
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
              left:
                type: hinge
                rotation: 1
                attachment:
                  type: hinge
                  rotation: 3
                  attachment:
                    type: brick
                    left:
                      type: hinge
                      rotation: 1
                      attachment:
                        type: hinge
                    right:
                      type: hinge
                      rotation: 1
              right:
                type: hinge
