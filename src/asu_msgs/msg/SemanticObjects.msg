# The object instances of the semantic map (asu_semantic_node, topic semantic/objects).
std_msgs/Header header          # frame_id = map
SemanticObject[] objects        # every current instance, by ascending id
uint32[] removed_ids            # instances gone since the previous message
