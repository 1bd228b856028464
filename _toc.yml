format: jb-book
root: book/intro
parts:
  - caption: Chapters
    chapters:
      - file: book/ch3/index
        sections:
          - file: book/ch3/histogram-equalisation
  - caption: Appendices
    chapters:
      - file: book/conventions
