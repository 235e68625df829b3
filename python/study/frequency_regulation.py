"""Frequency-regulation study (docs/studies/frequency-regulation.md); the code lives in the
package: hydrogenerator.studies.frequency_regulation. Same as
`python -m hydrogenerator.studies.frequency_regulation`.

usage: python python/study/frequency_regulation.py [--out target/study] [--stop 60] [--steps 1,10,20,50]
"""
import sys

from hydrogenerator.studies.frequency_regulation import main

if __name__ == "__main__":
    sys.exit(main())
