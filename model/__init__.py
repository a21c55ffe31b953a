"""fourrc.model"""
