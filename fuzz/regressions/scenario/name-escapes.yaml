name: ../../../x
