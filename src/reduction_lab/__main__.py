"""``python -m reduction_lab``: the same command line as the ``reduction-lab`` script."""

from reduction_lab.cli import main

if __name__ == "__main__":
    main()
