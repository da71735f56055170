"""The library of ``mastercurve check`` and ``mastercurve calibrate``: what e a LIGGGHTS contact really gives.

* :mod:`~mastercurve.check.deck`: ``check_deck``, a deck's report (read, evaluate, measure, compose);
* :mod:`~mastercurve.check.contacts`: the distinct contacts of a deck and the deck's tables for one;
* :mod:`~mastercurve.check.evaluate`: each contact through its law (reference e, steps, stability, warnings);
* :mod:`~mastercurve.check.measure`: e measured by the real LIGGGHTS on the registry's scenes;
* :mod:`~mastercurve.check.tangential`: the tangential tables of the contacts with friction;
* :mod:`~mastercurve.check.report`: the report as values;
* :mod:`~mastercurve.check.calibrate`: the damping setting of a law for a material and a target e.

The command line (:mod:`mastercurve.cli`) parses arguments and prints; it does no physics.
"""
