"""fourrc.eval"""
