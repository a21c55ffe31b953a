"""fourrc.synth"""
