"""fourrc.export"""
