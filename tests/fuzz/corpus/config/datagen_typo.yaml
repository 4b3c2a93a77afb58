families:
  maze:
    wal: 3
