"""fourrc.server"""
